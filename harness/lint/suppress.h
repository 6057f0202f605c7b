// NOLINT suppressions, clang-tidy style:
//   code;  // NOLINT                  every finding on this line
//   code;  // NOLINT(rule-a, rule-b)  those rules on this line
//   // NOLINTNEXTLINE(rule-a)         rule-a on the next line
// The marker counts only inside a comment (as the GLSL lexer sees comments, so a
// "//" inside a block comment is not a new one; in a YAML case file, after '#').
// Only rule findings are suppressible; compiler, link and include errors are not.
#pragma once
#include <map>
#include <string>

#include "core/diagnostic.h"
#include "lint/rule.h"

namespace sc::lint {

// True when `source` (the whole file `d` points into) suppresses `d`.
bool is_suppressed(const Diagnostic& d, const std::string& source);

// Removes suppressed findings (with their notes) from `fs`, reading files as needed
// (`sources` caches them by path); returns how many were removed.
int apply_suppressions(FindingList& fs, std::map<std::string, std::string>& sources);

}  // namespace sc::lint
