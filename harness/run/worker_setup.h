// What every worker process sets up for itself, in one place: run, bless,
// render, grade and the accuracy tools all pass a WorkerSetup to the pool
// (PoolOptions::worker_setup), which applies it once right after the fork and
// before the first job. The renderer itself is made lazily on the first job that
// draws (WorkerRenderer): GL drivers start threads, and threads do not survive
// fork, so it must never exist in the parent.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "render/renderer.h"

namespace sc {

// The address-space limit of a worker unless a command says otherwise: room for
// llvmpipe, its JIT and the largest case (4096x4096 RGBA32F renders, goldens and
// comparison buffers), while a shader or golden that would take the machine's
// memory fails its own case instead.
inline constexpr long kDefaultWorkerMemoryMb = 8192;

struct WorkerSetup {
  RendererConfig renderer;
  long memory_limit_mb = 0;  // RLIMIT_AS; 0 = none
  bool no_core_files = true; // a driver crash must not leave a core of a ~1 GB worker behind
};

// Applies the limits and environment of `setup` to this process (a fresh worker).
void apply_worker_setup(const WorkerSetup& setup);

// The hook for PoolOptions::worker_setup.
std::function<void()> worker_setup_hook(const WorkerSetup& setup);

// llvmpipe's rasteriser threads per worker: handing a 256x256 frame to threads
// costs more than drawing it inline (0.46 vs 0.6-1.0 ms, docs/BENCHMARKS.md); at
// 1024x1024 a worker with cores to spare draws in 5.5 instead of 9.1 ms. Several
// workers on few cores: inline, so workers do not fight over cores.
// -1 (leave it to Mesa) when the user set LP_NUM_THREADS.
int llvmpipe_threads(int jobs, long largest_frame_pixels);

// One worker's renderer, made on first use and kept for the worker's life.
class WorkerRenderer {
 public:
  explicit WorkerRenderer(RendererConfig config) : config_(std::move(config)) {}
  // Null with `error` when no renderer can be made (the error is remembered:
  // later calls do not retry).
  Renderer* get(std::string& error);
  // Drops the renderer (and what it compiled); the next get() makes a new one.
  void reset();

 private:
  RendererConfig config_;
  std::unique_ptr<Renderer> renderer_;
  std::string error_;
};

}  // namespace sc
