#include "lint/source.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sys/stat.h>

#include "core/text_util.h"

namespace sc::lint {

Origin SourceText::origin(int expanded_line) const {
  if (expanded_line <= 0 || expanded_line > static_cast<int>(origins.size())) return Origin{0, expanded_line};
  return origins[expanded_line - 1];
}

namespace {

bool file_exists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string dir_of(const std::string& p) {
  size_t slash = p.rfind('/');
  return slash == std::string::npos ? std::string() : p.substr(0, slash + 1);
}

// Recognises `#include "name"` / `#include <name>`; sets `quoted`.
bool parse_include(const std::string& line, std::string& name, bool& quoted) {
  size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return false;
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return false;
  i = line.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || (line[i] != '"' && line[i] != '<')) return false;
  quoted = line[i] == '"';
  size_t end = line.find(quoted ? '"' : '>', i + 1);
  if (end == std::string::npos) return false;
  name = line.substr(i + 1, end - i - 1);
  return true;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= text.size()) {
    size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

struct Expander {
  const std::vector<std::string>& include_dirs;
  SourceText& out;

  void expand(int file_index, std::vector<int>& chain) {
    std::vector<std::string> lines = split_lines(out.contents[file_index]);
    const std::string path = out.files[file_index];
    for (size_t i = 0; i < lines.size(); ++i) {
      std::string name;
      bool quoted = false;
      int line_no = static_cast<int>(i) + 1;
      if (!parse_include(lines[i], name, quoted)) {
        out.text += lines[i];
        out.text += '\n';
        out.origins.push_back(Origin{file_index, line_no});
        continue;
      }
      int col = static_cast<int>(lines[i].find(quoted ? '"' : '<')) + 1;
      std::string found;
      if (quoted && file_exists(dir_of(path) + name)) found = dir_of(path) + name;
      for (size_t d = 0; found.empty() && d < include_dirs.size(); ++d) {
        std::string dir = include_dirs[d];
        if (!dir.empty() && dir.back() != '/') dir += '/';
        if (file_exists(dir + name)) found = dir + name;
      }
      // The #include line itself becomes blank, so lines after it keep their numbers' meaning.
      out.text += '\n';
      out.origins.push_back(Origin{file_index, line_no});
      if (found.empty()) {
        out.diagnostics.push_back(make_error(path, line_no, col, "include",
                                             "cannot find include file '" + name + "'" +
                                                 (include_dirs.empty() ? " (no -I directories given)" : "")));
        continue;
      }
      int index = -1;
      for (size_t f = 0; f < out.files.size(); ++f)
        if (out.files[f] == found) index = static_cast<int>(f);
      if (index >= 0 && std::find(chain.begin(), chain.end(), index) != chain.end()) {
        out.diagnostics.push_back(make_error(path, line_no, col, "include", "'" + name + "' includes itself"));
        continue;
      }
      if (index < 0) {
        std::string text, err;
        if (!read_text_file(found, text, &err)) {
          out.diagnostics.push_back(make_error(path, line_no, col, "include", "cannot read '" + found + "': " + err));
          continue;
        }
        out.files.push_back(found);
        out.contents.push_back(text);
        index = static_cast<int>(out.files.size()) - 1;
      }
      if (chain.size() > 32) {
        out.diagnostics.push_back(make_error(path, line_no, col, "include", "includes nested too deeply"));
        continue;
      }
      chain.push_back(index);
      expand(index, chain);
      chain.pop_back();
    }
  }
};

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

const std::set<std::string>& storage_words() {
  static const std::set<std::string> s{"in", "out", "uniform", "attribute", "varying"};
  return s;
}
const std::set<std::string>& qualifier_words() {
  static const std::set<std::string> s{"flat", "smooth", "noperspective", "centroid", "invariant", "precise",
                                       "highp", "mediump", "lowp", "const", "sample", "patch"};
  return s;
}

size_t skip_balanced(const std::vector<Token>& t, size_t i, const char* open, const char* close) {
  int depth = 0;
  for (; i < t.size(); ++i) {
    if (t[i].text == open) ++depth;
    else if (t[i].text == close && --depth == 0) return i + 1;
  }
  return t.size();
}

void scan_declarations(ScannedSource& s) {
  const auto& t = s.tokens;
  size_t i = 0;
  while (i < t.size()) {
    size_t start = i;
    std::vector<std::string> quals;
    std::string storage;
    // Qualifiers and layout(...)
    while (i < t.size()) {
      if (t[i].text == "layout" && i + 1 < t.size() && t[i + 1].text == "(") {
        size_t end = skip_balanced(t, i + 1, "(", ")");
        std::string q;
        for (size_t k = i; k < end; ++k) q += t[k].text;
        quals.push_back(q);
        i = end;
      } else if (storage_words().count(t[i].text) && storage.empty()) {
        storage = t[i].text;
        ++i;
      } else if (qualifier_words().count(t[i].text)) {
        quals.push_back(t[i].text);
        ++i;
      } else {
        break;
      }
    }
    if (storage.empty()) {
      // Not a declaration we track: skip to the end of this statement or braced body.
      i = std::max(i, start);
      while (i < t.size() && t[i].text != ";" && t[i].text != "{") ++i;
      if (i < t.size() && t[i].text == "{") {
        i = skip_balanced(t, i, "{", "}");
        // struct X {...} [names];  — consume up to ';' if the next token is not a new statement
        if (i < t.size() && t[i].text == ";") ++i;
      } else if (i < t.size()) {
        ++i;
      }
      continue;
    }
    if (i >= t.size()) break;
    // Interface block: storage BlockName { ... } [instance [array]] ;
    if (t[i].kind == Token::Kind::identifier && i + 1 < t.size() && t[i + 1].text == "{") {
      Declaration d;
      d.storage = storage;
      d.qualifiers = quals;
      d.type = t[i].text;
      d.is_block = true;
      d.line = t[i].line;
      d.column = t[i].column;
      i = skip_balanced(t, i + 1, "{", "}");
      if (i < t.size() && t[i].kind == Token::Kind::identifier) {
        d.name = t[i].text;
        d.line = t[i].line;
        d.column = t[i].column;
      }
      while (i < t.size() && t[i].text != ";") ++i;
      if (i < t.size()) ++i;
      s.declarations.push_back(d);
      continue;
    }
    std::string type = t[i].text;
    ++i;
    if (i < t.size() && t[i].text == "[") {
      size_t end = skip_balanced(t, i, "[", "]");
      for (size_t k = i; k < end; ++k) type += t[k].text;
      i = end;
    }
    // name [array] [= init] {, name ...} ;
    while (i < t.size() && t[i].text != ";") {
      if (t[i].kind == Token::Kind::identifier) {
        Declaration d;
        d.storage = storage;
        d.qualifiers = quals;
        d.type = type;
        d.name = t[i].text;
        d.line = t[i].line;
        d.column = t[i].column;
        s.declarations.push_back(d);
        ++i;
        if (i < t.size() && t[i].text == "[") i = skip_balanced(t, i, "[", "]");
        // Skip an initialiser up to the next top-level ',' or ';'.
        int depth = 0;
        while (i < t.size()) {
          const std::string& x = t[i].text;
          if (x == "(" || x == "[" || x == "{") ++depth;
          else if (x == ")" || x == "]" || x == "}") --depth;
          else if (depth <= 0 && (x == "," || x == ";")) break;
          ++i;
        }
        if (i < t.size() && t[i].text == ",") ++i;
      } else {
        ++i;
      }
    }
    if (i < t.size()) ++i;
  }
}

}  // namespace

void load_source_text(const std::string& path, const std::string& text, const std::vector<std::string>& include_dirs,
                      SourceText& out) {
  out = SourceText{};
  out.files.push_back(path);
  out.contents.push_back(text);
  Expander e{include_dirs, out};
  std::vector<int> chain{0};
  e.expand(0, chain);
}

bool load_source(const std::string& path, const std::vector<std::string>& include_dirs, SourceText& out) {
  std::string text, err;
  if (!read_text_file(path, text, &err)) {
    out = SourceText{};
    out.files.push_back(path);
    out.contents.push_back("");
    out.diagnostics.push_back(make_error(path, 0, 0, "io", "cannot read file: " + err));
    return false;
  }
  load_source_text(path, text, include_dirs, out);
  return true;
}

ScannedSource scan_source(const std::string& text) {
  ScannedSource s;
  int line = 1;
  size_t line_start = 0;
  bool at_line_start = true;  // only white space so far on this line
  size_t i = 0, n = text.size();
  auto col = [&](size_t pos) { return static_cast<int>(pos - line_start) + 1; };
  while (i < n) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      at_line_start = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') { ++i; continue; }
    if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      size_t end = text.find('\n', i);
      if (end == std::string::npos) end = n;
      s.comments.push_back(Comment{text.substr(i + 2, end - i - 2), line});
      i = end;
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      size_t end = text.find("*/", i + 2);
      if (end == std::string::npos) end = n;
      s.comments.push_back(Comment{text.substr(i + 2, end - i - 2), line});
      for (size_t k = i; k < end && k < n; ++k)
        if (text[k] == '\n') { ++line; line_start = k + 1; }
      i = std::min(n, end + 2);
      continue;
    }
    if (c == '#' && at_line_start) {
      // A preprocessor line (with backslash continuations): record #version, skip the rest.
      size_t end = i;
      while (true) {
        end = text.find('\n', end);
        if (end == std::string::npos) { end = n; break; }
        if (end > 0 && text[end - 1] == '\\') { ++end; continue; }
        break;
      }
      std::string directive = text.substr(i + 1, end - i - 1);
      // Comments after a directive still count for NOLINT.
      size_t cpos = directive.find("//");
      if (cpos != std::string::npos) {
        s.comments.push_back(Comment{directive.substr(cpos + 2), line});
        directive = directive.substr(0, cpos);
      }
      std::string d = trim(directive);
      if (d.compare(0, 7, "version") == 0 && s.version == 0) {
        std::string rest = trim(d.substr(7));
        s.version = std::atoi(rest.c_str());
        size_t sp = rest.find_first_of(" \t");
        s.profile = sp == std::string::npos ? "" : trim(rest.substr(sp));
        s.version_line = line;
      }
      for (size_t k = i; k < end; ++k)
        if (text[k] == '\n') { ++line; line_start = k + 1; }
      i = end;
      continue;
    }
    at_line_start = false;
    Token tok;
    tok.line = line;
    tok.column = col(i);
    if (is_ident_start(c)) {
      size_t b = i;
      while (i < n && is_ident_char(text[i])) ++i;
      tok.kind = Token::Kind::identifier;
      tok.text = text.substr(b, i - b);
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      size_t b = i;
      if (c == '0' && i + 1 < n && (text[i + 1] == 'x' || text[i + 1] == 'X')) {
        i += 2;
        while (i < n && std::isxdigit(static_cast<unsigned char>(text[i]))) ++i;
      } else {
        while (i < n && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
        if (i < n && (text[i] == 'e' || text[i] == 'E')) {
          ++i;
          if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
          while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
        }
      }
      while (i < n && (text[i] == 'u' || text[i] == 'U' || text[i] == 'f' || text[i] == 'F' || text[i] == 'l' ||
                       text[i] == 'L'))
        ++i;
      tok.kind = Token::Kind::number;
      tok.text = text.substr(b, i - b);
    } else {
      static const char* two[] = {"==", "!=", "<=", ">=", "&&", "||", "^^", "++", "--", "+=", "-=",
                                  "*=", "/=", "%=", "<<", ">>", "&=", "|=", "^="};
      tok.kind = Token::Kind::punct;
      tok.text = std::string(1, c);
      for (const char* op : two)
        if (i + 1 < n && text[i] == op[0] && text[i + 1] == op[1]) tok.text = op;
      i += tok.text.size();
    }
    s.tokens.push_back(tok);
  }
  scan_declarations(s);
  return s;
}

const Declaration* find_declaration(const ScannedSource& s, const std::string& name,
                                    std::initializer_list<const char*> storages) {
  for (const auto& d : s.declarations) {
    if (d.name != name) continue;
    for (const char* st : storages)
      if (d.storage == st) return &d;
  }
  return nullptr;
}

}  // namespace sc::lint
