#include "lint/suppress.h"

#include "core/glsl_lexer.h"
#include "core/text_util.h"
#include "lint/rule_registry.h"

namespace sc::lint {

namespace {

// A comment's text with the line each of its characters is on.
struct CommentText {
  std::string text;
  int line = 0;  // line of text[0]
};

bool is_yaml(const std::string& file) {
  auto ends = [&](const char* ext) {
    std::string e = ext;
    return file.size() >= e.size() && file.compare(file.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".yaml") || ends(".yml");
}

std::vector<CommentText> comments_of(const std::string& source, bool yaml) {
  std::vector<CommentText> out;
  if (!yaml) {
    for (const glsl::Comment& c : glsl::lex(source).comments) out.push_back({c.text, c.line});
    return out;
  }
  // YAML: from a '#' to the end of its line.
  int line = 1;
  size_t start = 0;
  while (start <= source.size()) {
    size_t nl = source.find('\n', start);
    std::string text = source.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    size_t hash = text.find('#');
    if (hash != std::string::npos) out.push_back({text.substr(hash + 1), line});
    if (nl == std::string::npos) break;
    start = nl + 1;
    ++line;
  }
  return out;
}

// True when a `marker` on line `line` of one of the comments names `rule` (or names none).
bool marker_covers(const std::vector<CommentText>& comments, const std::string& marker, int line,
                   const std::string& rule) {
  for (const CommentText& c : comments) {
    const std::string& text = c.text;
    for (size_t pos = text.find(marker); pos != std::string::npos; pos = text.find(marker, pos + 1)) {
      int at = c.line;
      for (size_t k = 0; k < pos; ++k) at += text[k] == '\n';
      if (at != line) continue;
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
  }
  return false;
}

bool suppressible(const std::string& rule) {
  for (const auto& t : tool_finding_ids())
    if (rule == t.id) return false;
  return !rule.empty();
}

bool suppressed_by(const Diagnostic& d, const std::vector<CommentText>& comments) {
  if (d.line <= 0 || !suppressible(d.rule)) return false;
  if (marker_covers(comments, "NOLINT", d.line, d.rule)) return true;
  return d.line > 1 && marker_covers(comments, "NOLINTNEXTLINE", d.line - 1, d.rule);
}

}  // namespace

bool is_suppressed(const Diagnostic& d, const std::string& source) {
  return suppressed_by(d, comments_of(source, is_yaml(d.file)));
}

int apply_suppressions(FindingList& fs, std::map<std::string, std::string>& sources) {
  std::map<std::string, std::vector<CommentText>> comments;  // by file, lexed once
  int removed = 0;
  FindingList kept;
  for (Finding& f : fs) {
    const Diagnostic& d = f.diagnostic;
    auto it = comments.find(d.file);
    if (it == comments.end()) {
      auto src = sources.find(d.file);
      if (src == sources.end()) {
        std::string text;
        read_text_file(d.file, text);
        src = sources.emplace(d.file, text).first;
      }
      it = comments.emplace(d.file, comments_of(src->second, is_yaml(d.file))).first;
    }
    if (suppressed_by(d, it->second)) ++removed;
    else kept.push_back(std::move(f));
  }
  fs = std::move(kept);
  return removed;
}

}  // namespace sc::lint
