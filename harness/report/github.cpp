#include "report/github.h"

#include "core/github.h"

namespace sc {

std::string github_case_annotations(const CaseResult& r, const std::string& root, std::set<std::string>* seen) {
  std::string out;
  for (const Diagnostic& d : r.diagnostics) {
    std::string line = github_annotation(d, root);
    if (seen && !seen->insert(line).second) continue;
    out += line;
  }
  const VerdictInfo& v = verdict_info(r.verdict);
  if (v.is_failure && !r.file.empty()) {
    Diagnostic d = make_error(r.file, 1, 0, v.name, r.message.empty() ? std::string(v.name) : r.message);
    out += github_annotation(d, root, std::string("shadercheck ") + v.label + ": " + r.name);
  }
  return out;
}

}  // namespace sc
