#include "report/case_result.h"

namespace sc {

namespace {
const char* const kVerdictNames[] = {"pass",       "fail",    "nonfinite", "compile_error",
                                     "link_error", "timeout", "crash",     "error"};
}

const char* verdict_name(Verdict v) { return kVerdictNames[static_cast<int>(v)]; }

bool parse_verdict(const std::string& s, Verdict& out) {
  for (int i = 0; i < 8; ++i)
    if (s == kVerdictNames[i]) {
      out = static_cast<Verdict>(i);
      return true;
    }
  return false;
}

bool is_pass(const CaseResult& r) { return r.verdict == Verdict::pass; }

Summary summarize(const std::vector<CaseResult>& results, double wall_ms) {
  Summary s;
  s.total = static_cast<int>(results.size());
  for (const auto& r : results) ++s.counts[static_cast<int>(r.verdict)];
  s.time_ms = wall_ms;
  return s;
}

}  // namespace sc
