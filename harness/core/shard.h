// Splitting one batch over several machines or jobs: `--shard K/N` (K counts
// from 1), or the variables of the engine that started us. Each unit of work
// (a case, a student, a mutant, a sweep size) has a stable key - a case file's
// path relative to the suite folder it was found under, a submission's name -
// and belongs to shard (hash(key) mod N) + 1, so a rerun, or a rerun with more
// cases, sends every old unit to the same shard. `shadercheck merge` puts the
// shards' outputs back together (docs/SCALING.md).
#pragma once
#include <string>

namespace sc {

struct Shard {
  int index = 0;       // 0-based
  int count = 1;       // 1: not sharded
  std::string source;  // where it came from: "--shard", "TEST_SHARD_INDEX", "SLURM_ARRAY_TASK_ID"
  bool active() const { return count > 1; }
  // "K/N" with K from 1.
  std::string text() const { return std::to_string(index + 1) + "/" + std::to_string(count); }
};

// "K/N", 1 <= K <= N <= 1000000.
bool parse_shard(const std::string& text, Shard& out, std::string& error);

// Read in this order, first found wins:
//  - Bazel: TEST_TOTAL_SHARDS and TEST_SHARD_INDEX (0-based); TEST_SHARD_STATUS_FILE is
//    touched to tell Bazel that sharding is supported;
//  - Slurm array jobs: SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_MIN, _MAX, _STEP
//    and SLURM_ARRAY_TASK_COUNT (K = (ID - MIN) / STEP + 1, N = COUNT or (MAX - MIN) / STEP + 1).
// No variables: true with count 1. Inconsistent ones: false with `error`.
bool shard_from_environment(Shard& out, std::string& error);

// `flag` (the --shard value) when given, else the environment. `--shard 1/1`
// turns sharding off whatever the environment says.
bool resolve_shard(const std::string& flag, Shard& out, std::string& error);

// The shard (0-based) that owns `key`.
int shard_of(const std::string& key, int count);
inline bool shard_owns(const Shard& s, const std::string& key) { return !s.active() || shard_of(key, s.count) == s.index; }

}  // namespace sc
