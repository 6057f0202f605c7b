#include "core/diagnostic.h"

#include <sstream>

namespace sc {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::note: return "note";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "error";
}

bool parse_severity(const std::string& text, Severity& out) {
  if (text == "note") { out = Severity::note; return true; }
  if (text == "warning") { out = Severity::warning; return true; }
  if (text == "error") { out = Severity::error; return true; }
  return false;
}

namespace {

// SGR sequences, GCC's default GCC_COLORS: error=01;31, warning=01;35, note=01;36, locus=01, quote=01, fixit/caret=32.
constexpr const char* kReset = "\x1b[0m";
constexpr const char* kBold = "\x1b[1m";
constexpr const char* kCaret = "\x1b[1;32m";

const char* severity_color(Severity s) {
  switch (s) {
    case Severity::note: return "\x1b[1;36m";
    case Severity::warning: return "\x1b[1;35m";
    case Severity::error: return "\x1b[1;31m";
  }
  return "\x1b[1;31m";
}

}  // namespace

std::string format(const Diagnostic& d, bool color) {
  std::ostringstream os;
  if (!d.file.empty()) {
    if (color) os << kBold;
    os << d.file;
    if (d.line > 0) {
      os << ':' << d.line;
      if (d.column > 0) os << ':' << d.column;
    }
    os << ':';
    if (color) os << kReset;
    os << ' ';
  }
  if (color) os << severity_color(d.severity);
  os << severity_name(d.severity) << ':';
  if (color) os << kReset;
  os << ' ' << d.message;
  if (!d.rule.empty()) {
    os << " [";
    if (color) os << severity_color(d.severity);
    os << d.rule;
    if (color) os << kReset;
    os << ']';
  }
  return os.str();
}

std::string caret_excerpt(const Diagnostic& d, const std::string& source, bool color) {
  if (d.line <= 0) return "";
  int line = 1;
  size_t start = 0;
  while (line < d.line) {
    size_t nl = source.find('\n', start);
    if (nl == std::string::npos) return "";
    start = nl + 1;
    ++line;
  }
  size_t end = source.find('\n', start);
  std::string text = source.substr(start, end == std::string::npos ? std::string::npos : end - start);
  if (!text.empty() && text.back() == '\r') text.pop_back();
  std::string caret;
  if (d.column > 0) {
    // Keep tabs so the caret lines up under the same terminal tab stops.
    for (int i = 0; i + 1 < d.column && i < static_cast<int>(text.size()); ++i)
      caret += text[i] == '\t' ? '\t' : ' ';
    caret += '^';
  }
  if (caret.empty()) return "  " + text + "\n";
  return "  " + text + "\n  " + (color ? kCaret + caret + kReset : caret) + "\n";
}

bool has_errors(const Diagnostics& ds) {
  for (const auto& d : ds)
    if (d.severity == Severity::error) return true;
  return false;
}

Diagnostic make_error(std::string file, int line, int column, std::string rule, std::string message) {
  return Diagnostic{std::move(file), line, column, Severity::error, std::move(rule), std::move(message)};
}

Diagnostic make_warning(std::string file, int line, int column, std::string rule, std::string message) {
  return Diagnostic{std::move(file), line, column, Severity::warning, std::move(rule), std::move(message)};
}

}  // namespace sc
