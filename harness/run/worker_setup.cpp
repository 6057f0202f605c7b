#include "run/worker_setup.h"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>

namespace sc {

void apply_worker_setup(const WorkerSetup& setup) {
  if (setup.no_core_files) {
    rlimit none{0, 0};
    ::setrlimit(RLIMIT_CORE, &none);
  }
  if (setup.memory_limit_mb > 0) {
    rlim_t bytes = static_cast<rlim_t>(setup.memory_limit_mb) << 20;
    rlimit lim{bytes, bytes};
    ::setrlimit(RLIMIT_AS, &lim);
    // Each malloc arena reserves address space; under RLIMIT_AS a few are plenty
    // for a worker that draws on one thread.
    ::mallopt(M_ARENA_MAX, 2);
  }
}

std::function<void()> worker_setup_hook(const WorkerSetup& setup) {
  return [setup] { apply_worker_setup(setup); };
}

int llvmpipe_threads(int jobs, long largest_frame_pixels) {
  if (std::getenv("LP_NUM_THREADS")) return -1;
  long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
  long share = cores > 0 ? cores / std::max(1, jobs) : 1;
  return share >= 2 && largest_frame_pixels > 512L * 512L ? static_cast<int>(share) : 0;
}

Renderer* WorkerRenderer::get(std::string& error) {
  if (!renderer_ && error_.empty()) {
    renderer_ = make_renderer(config_, error_);
    if (!renderer_ && error_.empty()) error_ = "no renderer could be made";
  }
  if (!renderer_) error = error_;
  return renderer_.get();
}

void WorkerRenderer::reset() {
  renderer_.reset();
  error_.clear();
}

}  // namespace sc
