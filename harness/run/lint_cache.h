// Lint findings of a shader pair, kept across runs beside the golden digests
// ($SHADERCHECK_CACHE_DIR, GoldenDigests::default_dir()): a run whose shaders did
// not change since the last one skips glslang altogether (its start-up alone,
// ~20 ms, is most of what linting one pair costs: docs/BENCHMARKS.md). An entry
// holds the digests of what the findings were computed from - both shader files,
// the lint configuration that applies to them and this executable (a rebuilt
// linter may find other things) - and is used only while all of them match.
// Shaders that #include other files are never cached.
#pragma once
#include <string>

#include "core/diagnostic.h"

namespace sc {

class LintCache {
 public:
  explicit LintCache(std::string dir);  // "" = off (every lookup misses, store does nothing)
  bool lookup(const std::string& vertex, const std::string& fragment, Diagnostics& out);
  void store(const std::string& vertex, const std::string& fragment, const Diagnostics& findings);

 private:
  // The entry's file, and the digests its inputs must have; false: not cacheable.
  bool key(const std::string& vertex, const std::string& fragment, std::string& file, std::string& inputs);
  std::string dir_;
};

}  // namespace sc
