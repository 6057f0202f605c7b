#include "report/junit.h"

#include <cstdio>
#include <sstream>

#include "core/text_util.h"

namespace sc {

namespace {

bool is_failure(Verdict v) { return v == Verdict::fail || v == Verdict::nonfinite; }

std::string seconds(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", ms / 1000.0);
  return buf;
}

}  // namespace

std::string run_report_junit(const std::vector<CaseResult>& results, const Summary& summary,
                             const std::string& suite_name) {
  int failures = 0, errors = 0;
  for (const auto& r : results) {
    if (is_failure(r.verdict)) ++failures;
    else if (r.verdict != Verdict::pass) ++errors;
  }
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  os << "<testsuites name=\"" << xml_escape(suite_name) << "\" tests=\"" << results.size() << "\" failures=\""
     << failures << "\" errors=\"" << errors << "\" time=\"" << seconds(summary.time_ms) << "\">\n";
  os << "  <testsuite name=\"" << xml_escape(suite_name) << "\" tests=\"" << results.size() << "\" failures=\""
     << failures << "\" errors=\"" << errors << "\" skipped=\"0\" time=\"" << seconds(summary.time_ms) << "\">\n";
  for (const auto& r : results) {
    os << "    <testcase name=\"" << xml_escape(r.name) << "\" classname=\"" << xml_escape(r.file) << "\" time=\""
       << seconds(r.time_ms) << "\"";
    if (r.verdict == Verdict::pass) {
      os << "/>\n";
      continue;
    }
    os << ">\n";
    std::string tag = is_failure(r.verdict) ? "failure" : "error";
    std::string detail;
    for (const auto& d : r.diagnostics) detail += format(d) + "\n";
    os << "      <" << tag << " type=\"" << verdict_name(r.verdict) << "\" message=\"" << xml_escape(r.message)
       << "\">" << xml_escape(detail) << "</" << tag << ">\n";
    os << "    </testcase>\n";
  }
  os << "  </testsuite>\n</testsuites>\n";
  return os.str();
}

}  // namespace sc
