// `shadercheck sweep`: speed against accuracy over image sizes and comparators
// (harness/accuracy/sweep_run.h). scripts/sweep.sh runs it and draws docs/sweep.png.
#include <cstdio>
#include <iostream>
#include <thread>

#include "accuracy/sweep_run.h"
#include "cli/validators.h"
#include "cli/batch_cli.h"
#include "cli/commands.h"
#include "cli/renderer_option.h"
#include "cli/shard_option.h"
#include "core/exit_status.h"
#include "core/progress.h"
#include "core/terminal.h"
#include "core/text_util.h"

namespace sc {

int cmd_sweep(int argc, char** argv) {
  CLI::App app{"Run the corpus and the mutants of the shipped examples at each image size under each comparator "
               "and measure time per case and accuracy: mutants caught, correct shaders wrongly failed, wrong "
               "corpus shaders caught. The golden at each size is the reference shaders' own render, quantised "
               "as a PNG golden.",
               "sweep"};
  SweepOptions o;
  unsigned cores = std::thread::hardware_concurrency();
  o.pool.jobs = cores ? static_cast<int>(cores) : 1;
  o.setup.memory_limit_mb = kDefaultWorkerMemoryMb;
  bool sandbox = true;
  app.add_flag("!--no-sandbox", sandbox, "let workers keep their file, network and process rights");
  std::vector<std::string> comparators;
  std::string csv_path;
  bool quiet = false;
  app.add_option("--sizes", o.sizes, "image sizes (square; default 32 64 128 256 512 1024)")
      ->check(CLI::Range(8, 2048))->delimiter(',');
  app.add_option("--comparators", comparators, "exact, threshold, position, rmse (default: all)")->delimiter(',');
  app.add_option("--cases", o.cases_root, "the examples' case folders (default: cases)");
  app.add_option("--corpus", o.corpus_root, "the corpus (default: tests/accuracy/corpus)");
  app.add_option("--mutant-stride", o.mutant_stride, "use every Nth mutant only (default 1: all)")
      ->check(CLI::Range(1, 1000));
  app.add_option("-j,--jobs", o.pool.jobs, "worker processes (default: number of cores)")->check(CLI::Range(1, 256));
  app.add_option("--timeout", o.pool.timeout_s, "time limit per job in seconds (default 10)")
      ->check(finite_range(0.05, 86400.0));
  app.add_option("--csv", csv_path, "write the CSV to FILE (default: standard output)");
  app.add_flag("-q,--quiet", quiet, "no progress bar (drawn on standard error when that is a terminal) and no table");
  add_renderer_option(app, o.setup.renderer);
  std::string shard_text;
  add_shard_option(app, shard_text)->description(
      "measure only the image sizes shard K of N owns (key: the size); the shards' CSV rows together are the "
      "whole sweep's. Default: Bazel's or a Slurm array's variables; --shard 1/1 ignores them");
  app.footer("Time per case = draw + readback (steady state: a new program's JIT is left out) + decoding the\n"
             "PNG golden + the comparison. Exit status: 0 done; 2 usage error.");
  int status = 0;
  if (parse_or_exit(app, argc, argv, status)) return status;
  o.setup.sandbox = worker_sandbox_base(sandbox);
  Shard shard;
  if (!resolve_shard_option("sweep", shard_text, shard, std::cerr)) return to_int(ExitStatus::usage);
  if (shard.active()) {
    std::vector<int> mine;
    for (int size : o.sizes)
      if (shard_owns(shard, "size:" + std::to_string(size))) mine.push_back(size);
    if (mine.empty()) {
      std::cerr << "shadercheck sweep: shard " << shard.text() << " owns none of the " << o.sizes.size()
                << " sizes\n";
      return to_int(ExitStatus::ok);
    }
    o.sizes = mine;
  }
  if (!comparators.empty()) {
    o.comparators.clear();
    for (const std::string& c : comparators) {
      ComparatorKind k;
      if (!parse_comparator(c, k)) {
        std::cerr << "shadercheck sweep: error: unknown comparator '" << c << "' (exact, threshold, position, rmse)\n";
        return to_int(ExitStatus::usage);
      }
      o.comparators.push_back(k);
    }
  }
  Progress progress(std::cerr, Progress::choose(is_terminal(2), quiet), 0);
  SweepResult r = run_sweep(o, [&](size_t, size_t total) {
    progress.set_total(static_cast<int>(total));
    progress.step("sweep jobs");
  });
  progress.finish();
  for (const auto& d : r.problems) std::cerr << format(d) << "\n";
  if (has_errors(r.problems)) return to_int(ExitStatus::usage);
  const std::string csv = sweep_csv(r);
  if (csv_path.empty()) {
    std::cout << csv;
  } else {
    std::string why;
    if (!write_file_atomic(csv_path, csv, &why)) {
      std::cerr << csv_path << ": error: cannot write the CSV: " << why << "\n";
      return to_int(ExitStatus::usage);
    }
  }
  if (!quiet) {
    std::fprintf(stderr, "\n%5s %-10s %9s %9s %15s %15s\n", "size", "comparator", "ms/case", "caught", "correct failed",
                 "wrong caught");
    for (const SweepRow& x : r.rows)
      std::fprintf(stderr, "%5d %-10s %9.2f %4d/%-4d %8d/%-6d %8d/%-6d\n", x.size, comparator_name(x.comparator),
                   x.time_ms_median, x.mutants_caught, x.mutants_observable, x.correct_wrongly_failed, x.correct_total,
                   x.wrong_caught, x.wrong_total);
    std::fprintf(stderr, "%zu mutants, %zu corpus shaders, %zu jobs in %.1f s\n", r.mutants, r.corpus, r.jobs,
                 r.wall_ms / 1000.0);
  }
  return to_int(ExitStatus::ok);
}

}  // namespace sc
