#include "core/mesa_log.h"

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "core/text_util.h"

namespace sc {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!trim(line).empty()) out.push_back(line);
  }
  return out;
}

// Splits "error: text" / "warning: text" into a severity and the text.
bool take_severity(std::string& rest, Severity& sev) {
  rest = trim(rest);
  for (auto [word, s] : {std::pair<const char*, Severity>{"error:", Severity::error},
                         {"warning:", Severity::warning}, {"note:", Severity::note}}) {
    size_t n = std::strlen(word);
    if (rest.compare(0, n, word) == 0) {
      sev = s;
      rest = trim(rest.substr(n));
      return true;
    }
  }
  return false;
}

bool is_ident(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

Diagnostics parse_mesa_compile_log(const std::string& log, const std::string& file, const std::string& source,
                                   const std::string& rule) {
  Diagnostics out;
  for (const std::string& raw : lines_of(log)) {
    // "0:12(5): error: message"
    int str = 0, line = 0, col = 0;
    char* end = nullptr;
    const char* p = raw.c_str();
    str = static_cast<int>(std::strtol(p, &end, 10));
    (void)str;
    std::string rest = raw;
    if (end != p && *end == ':') {
      line = static_cast<int>(std::strtol(end + 1, &end, 10));
      if (*end == '(') {
        col = static_cast<int>(std::strtol(end + 1, &end, 10));
        if (*end == ')') ++end;
      }
      if (*end == ':') rest = end + 1;
    }
    Severity sev = Severity::error;
    if (!take_severity(rest, sev)) {
      // A continuation line of the previous message.
      if (!out.empty()) out.back().message += " " + trim(raw);
      continue;
    }
    out.push_back(Diagnostic{file, line, col, sev, rule, rest});
  }
  (void)source;
  return out;
}

bool find_declaration(const std::string& source, const std::string& identifier, int& line, int& column) {
  int ln = 1, col = 1;
  bool line_comment = false, block_comment = false;
  for (size_t i = 0; i < source.size(); ++i) {
    char c = source[i];
    if (c == '\n') {
      ++ln;
      col = 1;
      line_comment = false;
      continue;
    }
    if (!line_comment && !block_comment && c == '/' && i + 1 < source.size()) {
      if (source[i + 1] == '/') line_comment = true;
      if (source[i + 1] == '*') block_comment = true;
    } else if (block_comment && c == '*' && i + 1 < source.size() && source[i + 1] == '/') {
      block_comment = false;
      ++i;
      col += 2;
      continue;
    }
    if (!line_comment && !block_comment && source.compare(i, identifier.size(), identifier) == 0 &&
        (i == 0 || !is_ident(source[i - 1])) &&
        (i + identifier.size() >= source.size() || !is_ident(source[i + identifier.size()]))) {
      line = ln;
      column = col;
      return true;
    }
    ++col;
  }
  return false;
}

Diagnostics parse_mesa_link_log(const std::string& log, const std::string& vertex_file,
                                const std::string& vertex_source, const std::string& fragment_file,
                                const std::string& fragment_source, const std::string& rule) {
  Diagnostics out;
  for (const std::string& raw : lines_of(log)) {
    std::string rest = raw;
    Severity sev = Severity::error;
    if (!take_severity(rest, sev)) {
      if (!out.empty()) out.back().message += " " + trim(raw);
      continue;
    }
    Diagnostic d{fragment_file, 1, 0, sev, rule, rest};
    // Mesa quotes names as `name'. Prefer the stage the message names first.
    size_t open = rest.find('`');
    size_t close = open == std::string::npos ? open : rest.find('\'', open + 1);
    if (close != std::string::npos) {
      std::string ident = rest.substr(open + 1, close - open - 1);
      bool vertex_first = rest.find("vertex") != std::string::npos &&
                          (rest.find("fragment") == std::string::npos || rest.find("vertex") < rest.find("fragment"));
      int line = 0, col = 0;
      if (vertex_first && find_declaration(vertex_source, ident, line, col)) {
        d.file = vertex_file;
      } else if (find_declaration(fragment_source, ident, line, col)) {
        d.file = fragment_file;
      } else if (find_declaration(vertex_source, ident, line, col)) {
        d.file = vertex_file;
      }
      if (line > 0) {
        d.line = line;
        d.column = col;
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace sc
