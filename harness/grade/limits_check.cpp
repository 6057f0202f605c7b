#include "grade/limits_check.h"

#include <cstdio>

#include "core/rule_ids.h"

namespace sc {
namespace {

// "10 s", "2.5 s": a limit as the user typed it, not std::to_string's "10.000000".
std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

bool ran_out_of_memory(const CaseResult& r) {
  for (const Diagnostic& d : r.diagnostics)
    if (d.rule == rule_id::kGradeMemory) return true;
  return false;
}

}  // namespace

bool out_of_resources(const CaseResult& r, long memory_mb) {
  if (memory_mb <= 0) return false;
  return ran_out_of_memory(r) || r.verdict == Verdict::crash ||
         (r.verdict == Verdict::error && r.message.rfind("cannot render: ", 0) == 0);
}

std::string limits_problem(const std::string& case_name, const CaseResult& r, long memory_mb, double timeout_s) {
  const bool out_of_memory = ran_out_of_memory(r);
  // An error too: every student would get it (no GL context under the limit, on Debian 13).
  if (!(r.verdict == Verdict::crash || r.verdict == Verdict::timeout || r.verdict == Verdict::error || out_of_memory))
    return "";
  const std::string limit =
      r.verdict == Verdict::error && !out_of_memory
          ? (memory_mb > 0 ? "under a memory limit (" + std::to_string(memory_mb) +
                               " MiB) that is most often the limit: raise --memory-limit"
                         : std::string("the grader cannot render here: see the message"))
      : out_of_memory || r.verdict == Verdict::crash
          ? "the memory limit (" + (memory_mb > 0 ? std::to_string(memory_mb) + " MiB" : std::string("none")) +
                ") is too low for the lab's own shaders: raise --memory-limit"
      : memory_mb > 0
          // Under a tight address-space limit some drivers (Mesa's EGL on Debian
          // sid, and on 13 where /sys shows its devices) stall instead of failing: name both limits.
          ? "the time limit (" + format_seconds(timeout_s) + ") or the memory limit (" + std::to_string(memory_mb) +
                " MiB) is too low for the lab's own shaders: raise --memory-limit or --timeout"
          : "the time limit (" + format_seconds(timeout_s) + ") is too short for the lab's own shaders: raise --timeout";
  return "the reference shaders of case '" + case_name + "' do not render under the grader's limits (" +
         verdict_name(r.verdict) + (r.message.empty() ? "" : ": " + r.message) + "): " + limit +
         "; nobody was graded";
}

}  // namespace sc
