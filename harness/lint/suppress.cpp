#include "lint/suppress.h"

#include "core/text_util.h"
#include "lint/rule_registry.h"

namespace sc::lint {

namespace {

std::string line_of(const std::string& source, int line) {
  size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = source.find('\n', start);
    if (start == std::string::npos) return "";
    ++start;
  }
  size_t end = source.find('\n', start);
  return source.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// Looks for `marker` inside a comment on `text`; true if it names `rule` (or names none).
bool marker_covers(const std::string& text, const std::string& marker, const std::string& rule, bool yaml) {
  size_t comment = yaml ? text.find('#') : text.find("//");
  size_t block = yaml ? std::string::npos : text.find("/*");
  if (block != std::string::npos && (comment == std::string::npos || block < comment)) comment = block;
  if (comment == std::string::npos) return false;
  for (size_t pos = text.find(marker, comment); pos != std::string::npos; pos = text.find(marker, pos + 1)) {
    size_t after = pos + marker.size();
    // NOLINT must not match the start of NOLINTNEXTLINE.
    if (marker == "NOLINT" && text.compare(after, 8, "NEXTLINE") == 0) continue;
    if (after >= text.size() || text[after] != '(') return true;
    size_t close = text.find(')', after);
    std::string list = text.substr(after + 1, close == std::string::npos ? std::string::npos : close - after - 1);
    size_t s = 0;
    while (s <= list.size()) {
      size_t comma = list.find(',', s);
      std::string item = trim(list.substr(s, comma == std::string::npos ? std::string::npos : comma - s));
      if (item == rule || item == "*") return true;
      if (comma == std::string::npos) break;
      s = comma + 1;
    }
  }
  return false;
}

bool suppressible(const std::string& rule) {
  for (const auto& t : tool_finding_ids())
    if (rule == t.id) return false;
  return !rule.empty();
}

}  // namespace

bool is_suppressed(const Diagnostic& d, const std::string& source) {
  if (d.line <= 0 || !suppressible(d.rule)) return false;
  // Case files are YAML: their comments start with '#'.
  auto ends = [&](const char* ext) {
    std::string e = ext;
    return d.file.size() >= e.size() && d.file.compare(d.file.size() - e.size(), e.size(), e) == 0;
  };
  bool yaml = ends(".yaml") || ends(".yml");
  if (marker_covers(line_of(source, d.line), "NOLINT", d.rule, yaml)) return true;
  return d.line > 1 && marker_covers(line_of(source, d.line - 1), "NOLINTNEXTLINE", d.rule, yaml);
}

int apply_suppressions(Diagnostics& ds, std::map<std::string, std::string>& sources) {
  int removed = 0;
  Diagnostics kept;
  for (auto& d : ds) {
    auto it = sources.find(d.file);
    if (it == sources.end()) {
      std::string text;
      read_text_file(d.file, text);
      it = sources.emplace(d.file, text).first;
    }
    if (is_suppressed(d, it->second)) ++removed;
    else kept.push_back(std::move(d));
  }
  ds = std::move(kept);
  return removed;
}

}  // namespace sc::lint
