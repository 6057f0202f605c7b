// --shard K/N, the same on run, bless, grade, mutate and sweep; without it the
// sharding variables of Bazel and Slurm are read (core/shard.h). Resolved after
// parsing, so that a bad value in the environment is a usage error of its own.
#pragma once
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "core/shard.h"

namespace sc {

inline CLI::Option* add_shard_option(CLI::App& app, std::string& text) {
  return app
      .add_option("--shard", text,
                  "run only shard K of N (K from 1; stable: a case, student or mutant always lands in the same "
                  "shard). Default: Bazel's TEST_SHARD_INDEX/TEST_TOTAL_SHARDS, or a Slurm array's "
                  "SLURM_ARRAY_TASK_ID; --shard 1/1 ignores them. Combine the outputs with `shadercheck merge`")
      ->type_name("K/N");
}

// False with a message on `err` when neither the flag nor the environment name a shard
// correctly. A shard taken from the environment is announced on `err`, so a job that
// was not meant to be sharded does not silently run a part of its work.
inline bool resolve_shard_option(const std::string& command, const std::string& text, Shard& out,
                                 std::ostream& err) {
  std::string why;
  if (!resolve_shard(text, out, why)) {
    err << "shadercheck " << command << ": error: " << why << "\n";
    return false;
  }
  if (out.active() && out.source != "--shard")
    err << "shadercheck " << command << ": shard " << out.text() << " (from " << out.source
        << "; --shard 1/1 runs everything)\n";
  return true;
}

}  // namespace sc
