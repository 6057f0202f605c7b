#include "run/batch.h"

#include <algorithm>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include "cases/case_loader.h"
#include "lint/lint.h"

namespace fs = std::filesystem;

namespace sc {
namespace {

// Lint findings for each spec, one lint per distinct pair. The compiler's own
// messages are left out: the renderer's compiler reports those for the case.
std::vector<Diagnostics> lint_specs(const std::vector<CaseSpec>& specs) {
  lint::Linter linter;
  std::map<std::pair<std::string, std::string>, Diagnostics> by_pair;
  std::vector<Diagnostics> out(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    for (const ObjectSpec& o : specs[i].objects) {
      auto key = std::make_pair(o.shaders.vertex, o.shaders.fragment);
      auto it = by_pair.find(key);
      if (it == by_pair.end()) {
        Diagnostics keep;
        for (Diagnostic& d : linter.lint_pair(o.shaders.vertex, o.shaders.fragment).diagnostics)
          if (d.rule != "compile" && d.rule != "link" && d.rule != "io" && d.rule != "stage" && d.rule != "include")
            keep.push_back(std::move(d));
        it = by_pair.emplace(key, std::move(keep)).first;
      }
      out[i].insert(out[i].end(), it->second.begin(), it->second.end());
    }
  }
  return out;
}

// llvmpipe's rasteriser threads per worker, unless the user set LP_NUM_THREADS.
// Handing a 256x256 frame to threads costs more than drawing it inline (0.46 vs
// 0.6-1.0 ms, docs/BENCHMARKS.md); at 1024x1024 a worker with cores to spare
// draws in 5.5 instead of 9.1 ms. Several workers on few cores: inline, so
// workers do not fight over cores.
std::string llvmpipe_threads(const std::vector<CaseSpec>& specs, int jobs) {
  long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
  long share = cores > 0 ? cores / std::max(1, jobs) : 1;
  long largest = 0;
  for (const CaseSpec& s : specs) largest = std::max(largest, static_cast<long>(s.width) * s.height);
  return share >= 2 && largest > 512L * 512L ? std::to_string(share) : "0";
}

}  // namespace

std::vector<CaseSpec> load_cases(const std::vector<std::string>& paths, std::vector<CaseResult>& failed,
                                 Diagnostics& problems, std::vector<size_t>* order) {
  std::vector<CaseSpec> specs;
  std::vector<size_t> spec_pos, failed_pos;
  std::vector<std::string> files = find_case_files(paths, problems);
  for (size_t k = 0; k < files.size(); ++k) {
    const std::string& file = files[k];
    CaseLoad load = load_case_file(file);
    if (load.spec) {
      specs.push_back(std::move(*load.spec));
      spec_pos.push_back(k);
      continue;
    }
    failed_pos.push_back(k);
    CaseResult r;
    r.name = fs::path(file).stem().string();
    r.file = file;
    r.verdict = Verdict::error;
    r.message = "invalid case file";
    r.diagnostics = std::move(load.diagnostics);
    failed.push_back(std::move(r));
  }
  if (order) {
    *order = spec_pos;
    order->insert(order->end(), failed_pos.begin(), failed_pos.end());
  }
  return specs;
}

BatchResult run_batch(const BatchOptions& options, const ProgressFn& on_done) {
  auto t0 = std::chrono::steady_clock::now();
  BatchResult out;
  std::vector<CaseResult> failed;
  std::vector<size_t> order;
  std::vector<CaseSpec> specs = load_cases(options.paths, failed, out.problems, &order);

  for (const std::string* p : {&options.vertex_override, &options.fragment_override}) {
    std::error_code ec;
    if (!p->empty() && !fs::is_regular_file(*p, ec))
      out.problems.push_back(make_error(*p, 0, 0, "usage", "shader file not found"));
  }
  if (has_errors(out.problems)) return out;
  for (CaseSpec& s : specs) {
    if (!options.vertex_override.empty()) s.objects[0].shaders.vertex = options.vertex_override;
    if (!options.fragment_override.empty()) s.objects[0].shaders.fragment = options.fragment_override;
  }

  for (const CaseSpec& s : specs) {
    if (!s.golden.empty()) out.goldens.push_back(s.golden);
    for (const auto& a : s.alternates) out.goldens.push_back(a.path);
  }
  const int total = static_cast<int>(specs.size() + failed.size());
  int finished = 0;
  for (const CaseResult& r : failed) on_done(r, ++finished, total);

  // Each worker builds its renderer on its first job, after the fork: GL drivers
  // start threads, and threads do not survive fork.
  struct WorkerState {
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<CaseRunner> runner;
    std::string error;
  };
  auto state = std::make_shared<WorkerState>();
  const std::string lp_threads = llvmpipe_threads(specs, options.pool.jobs);
  JobFn job = [&, state](size_t i) -> CaseResult {
    if (!state->runner && state->error.empty()) {
      if (!std::getenv("LP_NUM_THREADS")) ::setenv("LP_NUM_THREADS", lp_threads.c_str(), 1);
      state->renderer = make_renderer(RendererConfig{}, state->error);
      if (state->renderer) state->runner = std::make_unique<CaseRunner>(*state->renderer, options.run);
    }
    if (!state->runner) {
      CaseResult r;
      r.name = specs[i].name;
      r.file = specs[i].file;
      r.verdict = Verdict::error;
      r.message = "cannot render: " + state->error;
      return r;
    }
    return state->runner->run(specs[i]);
  };
  SkeletonFn skeleton = [&](size_t i) {
    CaseResult r;
    r.name = specs[i].name;
    r.file = specs[i].file;
    return r;
  };
  std::vector<Diagnostics> lint_findings =
      options.lint ? lint_specs(specs) : std::vector<Diagnostics>(specs.size());
  std::vector<CaseResult> results(specs.size());
  run_pool(specs.size(), options.pool, job, skeleton, [&](size_t i, CaseResult&& r) {
    results[i] = std::move(r);
    results[i].diagnostics.insert(results[i].diagnostics.end(), lint_findings[i].begin(), lint_findings[i].end());
    on_done(results[i], ++finished, total);
  });

  // Back to input order, load failures where their files were found.
  results.insert(results.end(), failed.begin(), failed.end());
  out.results.resize(results.size());
  for (size_t k = 0; k < results.size(); ++k) out.results[order[k]] = std::move(results[k]);
  out.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace sc
