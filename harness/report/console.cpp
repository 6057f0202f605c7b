#include "report/console.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

namespace sc {
namespace {

std::string upper(const char* s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  return u;
}

}  // namespace

void print_case_line(std::ostream& os, const CaseResult& r, int index, int total, std::set<std::string>* seen) {
  char t[32];
  std::snprintf(t, sizeof(t), "%.1f ms", r.time_ms);
  os << upper(verdict_name(r.verdict)) << ": " << r.name << " (" << index << " of " << total << ") [" << t << "]";
  if (r.verdict != Verdict::pass && !r.message.empty()) os << "\n    " << r.message;
  os << "\n";
  for (const auto& d : r.diagnostics) {
    std::string line = format(d);
    if (seen && d.severity != Severity::error && !seen->insert(line).second) continue;
    os << "    " << line << "\n";
  }
}

void print_summary(std::ostream& os, const std::vector<CaseResult>& results, const Summary& s) {
  bool header = false;
  for (const auto& r : results) {
    if (r.verdict == Verdict::pass) continue;
    if (!header) {
      os << "\nCases that did not pass:\n";
      header = true;
    }
    os << "  " << upper(verdict_name(r.verdict)) << ": " << r.name << " (" << r.file << ")\n";
  }
  os << "\n";
  for (int i = 0; i < 8; ++i) {
    if (s.counts[i] == 0) continue;
    std::string label = verdict_name(static_cast<Verdict>(i));
    char line[96];
    std::snprintf(line, sizeof(line), "  %-14s: %d\n", label.c_str(), s.counts[i]);
    os << line;
  }
  int passed = s.counts[static_cast<int>(Verdict::pass)];
  char line[128];
  std::snprintf(line, sizeof(line), "%d passed, %d failed (%d cases in %.2f s)\n", passed, s.total - passed,
                s.total, s.time_ms / 1000.0);
  os << line;
}

}  // namespace sc
