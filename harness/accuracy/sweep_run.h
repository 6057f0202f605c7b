// The speed-accuracy sweep: the corpus and the mutants of the shipped examples,
// rendered at each size and judged by each comparator (comparators.h) against the
// reference shaders' own render at that size, quantised as a PNG golden holds it.
// Per (size, comparator): time per case, mutants caught, correct shaders wrongly
// failed, wrong corpus shaders caught.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "accuracy/comparators.h"
#include "core/diagnostic.h"
#include "run/worker_pool.h"
#include "run/worker_setup.h"

namespace sc {

struct SweepOptions {
  std::vector<int> sizes = {32, 64, 128, 256, 512, 1024};
  std::vector<ComparatorKind> comparators = all_comparators();
  std::string cases_root = "cases";                 // one folder per example
  std::string corpus_root = "tests/accuracy/corpus";  // <example>/{pass,equivalent,fail}/
  int mutant_stride = 1;                            // keep every Nth mutant (bounds the run time)
  PoolOptions pool;
  WorkerSetup setup;  // the workers' renderer (driver) and limits
};

struct SweepRow {
  int size = 0;
  ComparatorKind comparator = ComparatorKind::exact;
  long jobs = 0;
  double time_ms_median = 0, time_ms_mean = 0;   // render (steady) + golden decode + compare, per case
  double render_ms_median = 0, golden_ms_median = 0, compare_ms_median = 0;
  int mutants_observable = 0, mutants_caught = 0;
  int correct_total = 0, correct_wrongly_failed = 0;
  int wrong_total = 0, wrong_caught = 0;
};

struct SweepResult {
  std::vector<SweepRow> rows;
  Diagnostics problems;
  size_t jobs = 0, mutants = 0, corpus = 0;
  double wall_ms = 0;
};

using SweepProgress = std::function<void(size_t done, size_t total)>;
SweepResult run_sweep(const SweepOptions& options, const SweepProgress& progress);

std::string sweep_csv(const SweepResult& r);

}  // namespace sc
