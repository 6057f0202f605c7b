// `run --format github`: GitHub Actions annotations for a case as it finishes.
// Compile and link errors and lint findings go on the shader's own file:line:col
// (as each diagnostic says), other case diagnostics on the case file, and a case
// that does not pass gets an error on its case file titled with its verdict.
#pragma once
#include <set>
#include <string>

#include "run/case_result.h"

namespace sc {

// The workflow commands for `r`, one per line. `seen` (when given) holds the
// annotations already printed in this run: a finding on a shader pair that many
// cases share is annotated once.
std::string github_case_annotations(const CaseResult& r, const std::string& root, std::set<std::string>* seen = nullptr);

}  // namespace sc
