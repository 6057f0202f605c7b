// YAML case files -> CaseSpec. The only place in shadercheck that includes yaml-cpp.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cases/case_spec.h"
#include "core/diagnostic.h"

namespace sc {

struct CaseLoad {
  std::optional<CaseSpec> spec;  // set when the file had no errors
  Diagnostics diagnostics;       // every problem found, not just the first
};

// Reads and validates one case file. Paths inside it are resolved relative to it;
// missing shader files are errors here, a missing golden is left to the command.
CaseLoad load_case_file(const std::string& path);
// Same, from text already in memory (`path` names it in messages and anchors paths).
CaseLoad load_case_text(const std::string& text, const std::string& path);

// Expands case files and folders (recursively, *.yaml and *.yml, sorted) into case
// files; a path that does not exist is an error diagnostic.
std::vector<std::string> find_case_files(const std::vector<std::string>& paths, Diagnostics& diagnostics);

// The keys a case file may use at its top level (for docs and "did you mean").
const std::vector<std::string>& case_top_level_keys();

}  // namespace sc
