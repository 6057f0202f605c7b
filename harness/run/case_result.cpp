#include "run/case_result.h"

namespace sc {

Summary summarize(const std::vector<CaseResult>& results, double wall_ms) {
  Summary s;
  s.total = static_cast<int>(results.size());
  for (const auto& r : results) {
    ++s.counts[static_cast<size_t>(r.verdict)];
    if (is_failure(r.verdict)) ++s.failures;
    if (r.verdict == Verdict::interrupted) s.interrupted = true;
  }
  s.time_ms = wall_ms;
  return s;
}

ExitStatus exit_status_of(const std::vector<CaseResult>& results) {
  if (results.empty()) return ExitStatus::usage;
  ExitStatus worst = ExitStatus::ok;
  for (const auto& r : results) worst = worse(worst, verdict_info(r.verdict).exit);
  return worst;
}

}  // namespace sc
