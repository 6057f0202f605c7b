// The lint configuration file, .shadercheck-lint.yaml, found by walking up from the
// shader's folder (or given with --config):
//   rules:
//     float-equality: off          # disable a rule
//     pow-unclamped-base: error    # change its severity (note | warning | error)
// Compiler, link and include findings keep their severity and cannot be disabled.
#pragma once
#include <map>
#include <set>
#include <string>

#include "core/diagnostic.h"

namespace sc::lint {

inline const char* const kConfigFileName = ".shadercheck-lint.yaml";

struct LintConfig {
  std::string path;                            // "" = no file: the rules' defaults
  std::map<std::string, Severity> severities;  // by rule id
  std::set<std::string> disabled;
};

// The nearest .shadercheck-lint.yaml in the folder of `shader_path` or above it; "" if none.
std::string find_config_upward(const std::string& shader_path);

// Reads a config file; every problem is a "config" error diagnostic. Returns false if any.
bool load_config(const std::string& path, LintConfig& out, Diagnostics& diagnostics);

// Applies `config` to one finding: false when its rule is disabled, else its severity is set.
bool configure(const LintConfig& config, Diagnostic& d);

}  // namespace sc::lint
