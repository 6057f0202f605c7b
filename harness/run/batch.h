// A batch: find and load case files, apply --vertex/--fragment, run every case
// in the worker pool and collect the results in input order. Shared by the
// run, bless and render commands.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "cases/case_spec.h"
#include "run/case_runner.h"
#include "run/worker_pool.h"
#include "run/worker_setup.h"

namespace sc {

struct BatchOptions {
  std::vector<std::string> paths;  // case files and folders
  std::string vertex_override, fragment_override;
  RunOptions run;
  PoolOptions pool;
  WorkerSetup setup;  // renderer and limits of the workers
  bool sandbox = true;  // workers drop file, network and process rights after their renderer exists
  // Lint each distinct shader pair once (in the parent, before the workers start)
  // and add its rule findings to every case that draws it.
  bool lint = false;
};

struct BatchResult {
  std::vector<CaseResult> results;  // input order; case files that failed to load are `error` results
  Diagnostics problems;             // usage-level problems (missing paths, override files)
  std::vector<std::string> goldens; // every golden the loaded cases name (main and alternates)
  double wall_ms = 0;
  bool interrupted = false;         // SIGINT/SIGTERM: unfinished cases are `interrupted`
};

// `on_done(result, finished_count, total)` is called in the parent as each case
// finishes (for progress lines).
using ProgressFn = std::function<void(const CaseResult&, int, int)>;

BatchResult run_batch(const BatchOptions& options, const ProgressFn& on_done);

// The file name stem of each case's --out images: its name, made safe for a file
// name, and unique in the batch (two cases named alike in different folders get
// their folder path in the stem instead of overwriting each other's images).
std::vector<std::string> output_stems(const std::vector<CaseSpec>& specs);

// Loads cases without running them. A file that fails to load becomes an
// `error` result in `failed`. `order` gets, per loaded spec and then per failed
// file, its position among the files found, so reports keep the input order.
std::vector<CaseSpec> load_cases(const std::vector<std::string>& paths, std::vector<CaseResult>& failed,
                                 Diagnostics& problems, std::vector<size_t>* order = nullptr);

}  // namespace sc
