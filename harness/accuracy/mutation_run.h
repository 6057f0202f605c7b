// Mutation testing of a case suite: mutants of every shader the cases use, each
// run on every case that uses that shader, scored as killed / observable.
//   killed        some case does not pass (fail, nonfinite, timeout, crash);
//   survived      some render differs from the reference shaders' render, yet every case passes;
//   unobservable  proven equivalent for every scene (equivalence_proof), and no case
//                 kills it (not counted); a mutant that merely renders alike on the
//                 shipped scenes is a survivor;
//   invalid       the mutant does not compile or link (not counted).
#pragma once
#include <string>
#include <vector>

#include "accuracy/mutator.h"
#include "accuracy/variant_run.h"
#include "cases/case_spec.h"
#include "core/diagnostic.h"
#include "core/shard.h"
#include "run/worker_pool.h"
#include "run/worker_setup.h"

namespace sc {

struct MutantResult {
  enum class Status { killed, survived, unobservable, invalid };
  Status status = Status::invalid;
  std::string shader;                 // the reference shader file the mutant edits
  Mutant mutant;
  std::vector<std::string> killed_by;  // "case: verdict"
  std::vector<std::string> differs_in; // cases whose render differs from the reference's
  std::string hint;                    // for survivors and unobservable mutants
};

const char* mutant_status_name(MutantResult::Status s);

struct MutationReport {
  std::vector<MutantResult> mutants;
  int killed = 0, survived = 0, unobservable = 0, invalid = 0;
  double score() const { return killed + survived ? 100.0 * killed / (killed + survived) : 100.0; }
  std::vector<std::string> reference_failures;  // cases the reference shaders themselves do not pass
  Diagnostics problems;
  double wall_ms = 0;
};

struct MutationOptions {
  PoolOptions pool;
  WorkerSetup setup;  // the workers' renderer (driver) and limits
  std::vector<std::string> only;  // limit to these shader files (file names or paths); empty = all
  VariantProgress progress;       // called in the parent as each (mutant, case) job finishes
  Shard shard;                    // run only the mutants this shard owns (mutant_shard_key)
};

// A mutant's shard key: the shader's file name, the edit's position, operator and new text.
std::string mutant_shard_key(const std::string& shader, const Mutant& m);

// The mutants of each shader the specs use: (shader path, mutant), in path order.
std::vector<std::pair<std::string, Mutant>> suite_mutants(const std::vector<CaseSpec>& specs,
                                                          const std::vector<std::string>& only, Diagnostics& problems);

MutationReport run_mutation(const std::vector<CaseSpec>& specs, const MutationOptions& options);

// Why a mutant cannot change any render of any scene ("" when nothing proves it):
// the mutant's own proof (mutator_operators.h), or alpha above 1 when every golden
// of the shader is a PNG.
std::string equivalence_proof(const Mutant& m, bool png_goldens_only);

// What would expose an unobservable or surviving mutant (docs/ACCURACY.md).
std::string mutant_hint(const Mutant& m, bool unobservable);

}  // namespace sc
