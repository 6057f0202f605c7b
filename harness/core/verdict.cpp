#include "core/verdict.h"

namespace sc {

// The table is indexed by the enum: a verdict added out of order fails here.
static_assert([] {
  for (size_t i = 0; i < kVerdictCount; ++i)
    if (static_cast<size_t>(kVerdicts[i].verdict) != i) return false;
  return true;
}(), "kVerdicts must list the verdicts in enum order");

const VerdictInfo& verdict_info(Verdict v) {
  size_t i = static_cast<size_t>(v);
  return kVerdicts[i < kVerdictCount ? i : static_cast<size_t>(Verdict::error)];
}

bool parse_verdict(const std::string& s, Verdict& out) {
  for (const VerdictInfo& info : kVerdicts)
    if (s == info.name) {
      out = info.verdict;
      return true;
    }
  return false;
}

}  // namespace sc
