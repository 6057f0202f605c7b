// Runs shader variants (mutants, corpus shaders) on cases in the worker pool and
// compares each render with the golden, with the reference shaders' own render of
// the same case (was the variant observable at all?) and, for the sweep, with
// every comparator variant. Rendering happens in the workers only; each worker
// renders a case's reference once and keeps it.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "accuracy/job_outcome.h"
#include "cases/case_spec.h"
#include "run/worker_pool.h"
#include "run/worker_setup.h"

namespace sc {

struct Variant {
  std::string label;
  // Mutants: every object whose vertex or fragment shader is the key uses the value instead.
  std::map<std::string, std::string> replace;
  // Corpus shaders: replace the main object's (objects[0]) shaders, like run --vertex/--fragment.
  std::string vertex_override, fragment_override;
};

struct VariantJob {
  int variant = -1;      // index into the variants; -1 = the case's own reference shaders
  size_t case_index = 0;
  int size = 0;          // width = height = size; 0 = the case's own size
};

struct VariantRunOptions {
  PoolOptions pool;
  WorkerSetup setup;  // renderer (driver) and limits of the workers
  // false: the case's golden file and tolerance (mutate). true: the reference shaders'
  // render at the job's size, quantised as a PNG golden holds it (sweep), and every comparator.
  bool golden_from_reference = false;
  // Time a variant's draw on its second render in each worker and size: llvmpipe's JIT of a
  // new program (~50 ms, once per program) depends on neither size nor comparator.
  bool steady_timing = false;
};

using VariantProgress = std::function<void(size_t done, size_t total)>;

// One outcome per job, in job order.
std::vector<JobOutcome> run_variant_jobs(const std::vector<CaseSpec>& specs, const std::vector<Variant>& variants,
                                         const std::vector<VariantJob>& jobs, const VariantRunOptions& options,
                                         const VariantProgress& progress);

// The case as a variant changes it.
CaseSpec apply_variant(const CaseSpec& spec, const Variant& v);

}  // namespace sc
