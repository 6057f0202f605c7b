#include "report/console.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

namespace sc {

namespace {

// The verdict label, green when it is not a failure and red when it is (with colour).
std::string label(Verdict v, bool color) {
  const VerdictInfo& info = verdict_info(v);
  if (!color) return info.label;
  return std::string(info.is_failure ? "\x1b[1;31m" : "\x1b[1;32m") + info.label + "\x1b[0m";
}

}  // namespace

void print_case_line(std::ostream& os, const CaseResult& r, int index, int total, std::set<std::string>* seen,
                     const ConsoleStyle& style) {
  char t[32];
  std::snprintf(t, sizeof(t), "%.1f ms", r.time_ms);
  os << label(r.verdict, style.color) << ": " << r.name << " (" << index << " of " << total << ") [" << t << "]";
  if (r.verdict != Verdict::pass && !r.message.empty()) os << "\n    " << r.message;
  os << "\n";
  if (!style.diagnostics) return;
  for (const auto& d : r.diagnostics) {
    std::string line = format(d);
    if (seen && d.severity != Severity::error && !seen->insert(line).second) continue;
    os << "    " << (style.color ? format(d, true) : line) << "\n";
  }
}

void print_summary(std::ostream& os, const std::vector<CaseResult>& results, const Summary& s,
                   const ConsoleStyle& style) {
  bool header = false;
  for (const auto& r : results) {
    if (!is_failure(r.verdict)) continue;
    if (!header) {
      os << "\nCases that did not pass:\n";
      header = true;
    }
    os << "  " << label(r.verdict, style.color) << ": " << r.name << " (" << r.file << ")\n";
  }
  os << "\n";
  for (const VerdictInfo& info : kVerdicts) {
    int n = s.counts[static_cast<size_t>(info.verdict)];
    if (n == 0) continue;
    char line[96];
    std::snprintf(line, sizeof(line), "  %-14s: %d\n", info.name, n);
    os << line;
  }
  char line[160];
  std::snprintf(line, sizeof(line), "%d passed, %d failed (%d cases in %.2f s)%s\n", s.total - s.failures,
                s.failures, s.total, s.time_ms / 1000.0, s.interrupted ? ", interrupted" : "");
  os << line;
}

}  // namespace sc
