#include "lint/source.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sys/stat.h>

#include "core/rule_ids.h"
#include "core/text_util.h"

namespace sc::lint {

Origin SourceText::origin(int expanded_line) const {
  if (expanded_line <= 0 || expanded_line > static_cast<int>(origins.size())) return Origin{0, expanded_line};
  return origins[expanded_line - 1];
}

namespace {

bool file_exists(const std::string& p, const UnsavedFiles* unsaved) {
  if (unsaved) return unsaved->exists(p);
  struct stat st;
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string dir_of(const std::string& p) {
  size_t slash = p.rfind('/');
  return slash == std::string::npos ? std::string() : p.substr(0, slash + 1);
}

// The #include directives of a file by the line they start on: what the lexer calls
// a directive, so one inside a comment is not one. Each gives the header's text
// (without its quotes or brackets), whether it was quoted, its column and last line.
struct IncludeDirective {
  std::string name;
  bool quoted = false;
  int column = 0;
  int end_line = 0;
};

std::map<int, IncludeDirective> include_directives(const std::string& text) {
  std::map<int, IncludeDirective> out;
  glsl::LexedText lexed = glsl::lex(text);
  for (const glsl::Directive& d : lexed.directives) {
    if (d.name != "include" || d.first + 2 >= d.last) continue;
    const glsl::Token& h = lexed.tokens[d.first + 2];
    if (h.kind != glsl::TokenKind::header || h.text.size() < 2) continue;  // `#include x`: glslang reports it
    out[d.line] = IncludeDirective{h.text.substr(1, h.text.size() - 2), h.text[0] == '"', h.column, d.end_line};
  }
  return out;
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

// The real path of `p` ("" when it cannot be resolved).
std::string real_path(const std::string& p) {
  std::error_code ec;
  std::filesystem::path r = std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec);
  return ec ? std::string() : r.string();
}

bool is_under(const std::string& path, const std::string& root) {
  if (root.empty() || path.empty()) return false;
  if (path == root) return true;
  const std::string prefix = root.back() == '/' ? root : root + "/";
  return path.compare(0, prefix.size(), prefix) == 0;
}

struct Expander {
  const std::vector<std::string>& include_dirs;
  SourceText& out;
  const UnsavedFiles* unsaved;
  std::vector<std::string> roots;  // real paths: the top-level file's folder, the -I folders

  bool inside_roots(const std::string& file) const {
    const std::string r = real_path(file);
    for (const std::string& root : roots)
      if (is_under(r, root)) return true;
    return false;
  }

  void expand(int file_index, std::vector<int>& chain) {
    std::vector<std::string> lines = split_lines(out.contents[file_index]);
    std::map<int, IncludeDirective> includes = include_directives(out.contents[file_index]);
    const std::string path = out.files[file_index];
    for (size_t i = 0; i < lines.size(); ++i) {
      int line_no = static_cast<int>(i) + 1;
      auto inc = includes.find(line_no);
      if (inc == includes.end()) {
        out.text += lines[i];
        out.text += '\n';
        out.origins.push_back(Origin{file_index, line_no});
        continue;
      }
      const std::string& name = inc->second.name;
      const bool quoted = inc->second.quoted;
      const int col = inc->second.column;
      // The #include line (and its continuation lines) become blank, so lines after it
      // keep their numbers' meaning.
      for (int l = line_no; l <= std::max(line_no, inc->second.end_line) && static_cast<size_t>(l) <= lines.size(); ++l) {
        out.text += '\n';
        out.origins.push_back(Origin{file_index, l});
      }
      i = static_cast<size_t>(std::max(line_no, inc->second.end_line)) - 1;
      std::string found;
      if (quoted && file_exists(dir_of(path) + name, unsaved)) found = dir_of(path) + name;
      for (size_t d = 0; found.empty() && d < include_dirs.size(); ++d) {
        std::string dir = include_dirs[d];
        if (!dir.empty() && dir.back() != '/') dir += '/';
        if (file_exists(dir + name, unsaved)) found = dir + name;
      }
      if (found.empty()) {
        out.diagnostics.push_back(make_error(path, line_no, col, rule_id::kInclude,
                                             "cannot find include file '" + name + "'" +
                                                 (include_dirs.empty() ? " (no -I directories given)" : "")));
        continue;
      }
      // An include stays inside the linted shader's folder tree or an -I folder, after
      // symlinks are resolved: `#include "../../etc/x"` in a pull request must not
      // print another file's lines (docs/SECURITY.md). Only the path is named.
      if (!inside_roots(found)) {
        out.diagnostics.push_back(make_error(path, line_no, col, rule_id::kInclude,
                                             "'" + name + "' resolves outside the shader's folder and the -I folders: "
                                             "not read"));
        continue;
      }
      int index = -1;
      for (size_t f = 0; f < out.files.size(); ++f)
        if (out.files[f] == found) index = static_cast<int>(f);
      if (index >= 0 && std::find(chain.begin(), chain.end(), index) != chain.end()) {
        out.diagnostics.push_back(make_error(path, line_no, col, rule_id::kInclude, "'" + name + "' includes itself"));
        continue;
      }
      if (index < 0) {
        std::string text, err;
        if (!read_source_file(unsaved, found, text, &err)) {
          out.diagnostics.push_back(make_error(path, line_no, col, rule_id::kInclude, "cannot read '" + found + "': " + err));
          continue;
        }
        out.files.push_back(found);
        out.contents.push_back(text);
        index = static_cast<int>(out.files.size()) - 1;
      }
      if (chain.size() > 32) {
        out.diagnostics.push_back(make_error(path, line_no, col, rule_id::kInclude, "includes nested too deeply"));
        continue;
      }
      chain.push_back(index);
      expand(index, chain);
      chain.pop_back();
    }
  }
};

}  // namespace

void load_source_text(const std::string& path, const std::string& text, const std::vector<std::string>& include_dirs,
                      SourceText& out, const UnsavedFiles* unsaved) {
  out = SourceText{};
  out.files.push_back(path);
  out.contents.push_back(text);
  Expander e{include_dirs, out, unsaved, {}};
  const std::string top = dir_of(path);
  e.roots.push_back(real_path(top.empty() ? "." : top));
  for (const std::string& d : include_dirs) e.roots.push_back(real_path(d));
  std::vector<int> chain{0};
  e.expand(0, chain);
}

bool load_source(const std::string& path, const std::vector<std::string>& include_dirs, SourceText& out,
                 const UnsavedFiles* unsaved) {
  std::string text, err;
  if (!read_source_file(unsaved, path, text, &err)) {
    out = SourceText{};
    out.files.push_back(path);
    out.contents.push_back("");
    out.diagnostics.push_back(make_error(path, 0, 0, rule_id::kIo, "cannot read file: " + err));
    return false;
  }
  load_source_text(path, text, include_dirs, out, unsaved);
  return true;
}

ScannedSource scan_source(const std::string& text) {
  ScannedSource s;
  // A UTF-8 byte-order mark is lexed as blanks (same offsets): the directive after it is
  // still the file's #version for the front end and the rules. glslang is given the text
  // as it is and rejects the mark, which its log parser names (lint/compiler.cpp).
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) s.lexed = glsl::lex("   " + text.substr(3));
  else s.lexed = glsl::lex(text);
  for (const glsl::Token& t : s.lexed.tokens)
    if (!t.directive) s.tokens.push_back(t);
  glsl::VersionDirective v = glsl::find_version(s.lexed);
  s.version = v.number;
  s.profile = v.profile;
  s.version_line = v.line;
  return s;
}

}  // namespace sc::lint
