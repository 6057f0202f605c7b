#include "lint/compiler.h"

#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <mutex>
#include <sstream>

#include "core/rule_ids.h"
#include "core/text_util.h"
#include "lint/ast_util.h"
#include "lint/glslang_child.h"

namespace sc::lint {

namespace {

// The name glslang prints in its log; every location is mapped back through the
// unit's line map, so the real path never needs to survive glslang's formatting.
const char* const kLogName = "shader";

// The column of `word` on expanded line `line` (glslang 12 gives none): the first token
// with that text, else the first whole-word occurrence in the text ('#version' is two
// tokens); 0 when it is not on the line.
int column_of(const StageUnit& unit, int line, const std::string& word) {
  if (word.empty()) return 0;
  for (const glsl::Token& t : unit.scan.lexed.tokens)
    if (t.line == line && t.text == word) return t.column;
  const std::string& text = unit.source.text;
  size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string::npos) return 0;
    ++start;
  }
  size_t end = text.find('\n', start);
  std::string s = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t pos = s.find(word); pos != std::string::npos; pos = s.find(word, pos + 1)) {
    bool left = pos == 0 || !ident(s[pos - 1]) || !ident(word[0]);
    bool right = pos + word.size() >= s.size() || !ident(s[pos + word.size()]) || !ident(word.back());
    if (left && right) return static_cast<int>(pos) + 1;
  }
  return 0;
}

// glslang numbers lines after `#line N [S]` from N (and names the string S): the expanded
// line a (name, line) of its log stands for. Without #line they are the same.
int expanded_line_of(const StageUnit& unit, const std::string& name, int line) {
  struct Region {
    int first_expanded, first_logical;
    std::string name;
  };
  std::vector<Region> regions{{1, 1, kLogName}};
  const glsl::LexedText& lexed = unit.scan.lexed;
  for (const glsl::Directive& d : lexed.directives) {
    if (d.name != "line" || d.first + 2 >= d.last) continue;
    const glsl::Token& n = lexed.tokens[d.first + 2];
    if (n.kind != glsl::TokenKind::number) continue;
    std::string source = regions.back().name;
    if (d.first + 3 < d.last && lexed.tokens[d.first + 3].kind == glsl::TokenKind::number)
      source = std::to_string(std::atoi(lexed.tokens[d.first + 3].text.c_str()));
    regions.push_back(Region{d.end_line + 1, std::atoi(n.text.c_str()), source});
  }
  if (regions.size() == 1) return line;
  auto same_name = [&](const std::string& a) { return a == name || ((a == kLogName || a == "0") && (name == kLogName || name == "0")); };
  for (size_t i = 0; i < regions.size(); ++i) {
    const Region& r = regions[i];
    int expanded = r.first_expanded + (line - r.first_logical);
    int end = i + 1 < regions.size() ? regions[i + 1].first_expanded : INT_MAX;
    if (same_name(r.name) && line >= r.first_logical && expanded < end) return expanded;
  }
  return line;
}

}  // namespace

void ensure_glslang_initialized() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

namespace {

// The column of the directive's '#' (0 when the text has no such directive).
int directive_column(const StageUnit& unit, const std::string& name) {
  for (const glsl::Directive& d : unit.scan.lexed.directives)
    if (d.name == name) return d.column;
  return 0;
}

bool starts_with_bom(const std::string& text) { return text.compare(0, 3, "\xEF\xBB\xBF") == 0; }

// True when #version is the file's first token (after a byte-order mark, comments and blank
// lines): glslang's "'#version': must occur first" is then the mark's doing too.
bool version_comes_first(const StageUnit& unit) {
  const std::vector<glsl::Token>& toks = unit.scan.lexed.tokens;
  return unit.scan.version_line != 0 && !toks.empty() && toks[0].directive && toks[0].line == unit.scan.version_line;
}

}  // namespace

bool drop_bom_errors(const StageUnit& unit, Diagnostics& out) {
  if (!starts_with_bom(unit.source.text)) return false;
  const std::string file = unit.source.files[0];
  const bool version_first = version_comes_first(unit);
  auto caused = [&](const Diagnostic& d) {
    if (d.severity != Severity::error || d.file != file) return false;
    return d.line == 1 || (version_first && d.line == unit.scan.version_line &&
                           (d.message.find("must occur first") != std::string::npos ||       // glslang
                            d.message.find("must appear on the first line") != std::string::npos));  // Mesa
  };
  const size_t before = out.size();
  out.erase(std::remove_if(out.begin(), out.end(), caused), out.end());
  return out.size() != before;
}

namespace {

// A UTF-8 byte-order mark before the first line: glslang stops at it with "unexpected
// token", so its errors on that line (and a "#version must occur first" it causes) are
// replaced by one that names the mark and how to remove it.
void replace_bom_errors(const StageUnit& unit, Diagnostics& out) {
  const bool version_first = version_comes_first(unit);
  if (!drop_bom_errors(unit, out)) return;
  const std::string file = unit.source.files[0];
  std::string what = version_first ? "precedes '#version'" : "starts the file";
  out.insert(out.begin(), Diagnostic{file, 1, 1, Severity::error, rule_id::kCompile,
                                     "a UTF-8 byte-order mark (the bytes EF BB BF) " + what +
                                         ": glslang ('unexpected token') and Mesa reject "
                                         "the shader there; save the file as UTF-8 without a BOM (\"UTF-8\", not "
                                         "\"UTF-8 with BOM\", in the editor's encoding) or remove it with sed -i "
                                         "'1s/^\\xEF\\xBB\\xBF//' FILE"});
}

// "#version: compute shaders require ..." (glslang's checks of the directive, unlocated): on
// the #version line when there is one, else on the file.
Diagnostic directive_message(const StageUnit& unit, Severity sev, const std::string& rule, const std::string& name,
                             const std::string& msg) {
  int line = name == "#version" ? unit.scan.version_line : 0;
  int col = line ? directive_column(unit, name.substr(1)) : 0;
  Origin o = unit.source.origin(line);
  return Diagnostic{unit.source.files[o.file], line ? o.line : 0, col, sev, rule, trim(msg)};
}

}  // namespace

Diagnostics parse_glslang_log(const std::string& log, const StageUnit& unit, const std::string& rule) {
  Diagnostics out;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    Severity sev;
    size_t p;
    if (line.compare(0, 7, "ERROR: ") == 0) { sev = Severity::error; p = 7; }
    else if (line.compare(0, 9, "WARNING: ") == 0) { sev = Severity::warning; p = 9; }
    else continue;
    // "shader:12: ...", or "3:12: ..." after `#line 10 3` renamed the source string.
    std::string rest = line.substr(p);
    size_t name_end = rest.find(':');
    if (name_end == std::string::npos) continue;
    std::string name = rest.substr(0, name_end);
    if (name.size() > 1 && name[0] == '#') {
      // A message about a directive as a whole, without a line: the reason a geometry or
      // compute shader without #version is rejected ("#version: geometry shaders require ...").
      out.push_back(directive_message(unit, sev, rule, name, rest.substr(name_end + 1)));
      continue;
    }
    bool number = !name.empty() && name.find_first_not_of("0123456789") == std::string::npos;
    if (name != kLogName && !number) continue;
    rest = rest.substr(name_end + 1);
    size_t colon = rest.find(':');
    if (colon == std::string::npos || colon == 0 || rest.find_first_not_of("0123456789") != colon)
      continue;  // summaries: "N compilation errors."
    int expanded_line = expanded_line_of(unit, name, std::atoi(rest.substr(0, colon).c_str()));
    // glslang 15 and later: "line:col:".
    int glslang_column = 0;
    size_t digits = rest.find_first_not_of("0123456789", colon + 1);
    if (digits != std::string::npos && digits > colon + 1 && rest[digits] == ':') {
      glslang_column = std::atoi(rest.substr(colon + 1, digits - colon - 1).c_str());
      colon = digits;
    }
    std::string msg = rest.substr(colon + 1);
    while (!msg.empty() && msg.front() == ' ') msg.erase(0, 1);
    // "'token' : message" -> "'token': message", and the token gives the column.
    std::string token;
    if (!msg.empty() && msg[0] == '\'') {
      size_t close = msg.find("' : ");
      if (close != std::string::npos) {
        token = msg.substr(1, close - 1);
        msg = "'" + token + "': " + msg.substr(close + 4);
      }
    }
    if (msg.find("compilation terminated") != std::string::npos) continue;
    // glslang pads with spaces ("'+':  wrong operand types", "identifier "): tidy them.
    std::string tidy;
    for (char c : msg)
      if (!(c == ' ' && !tidy.empty() && tidy.back() == ' ')) tidy += c;
    msg = trim(tidy);
    Origin o = unit.source.origin(expanded_line);
    int col = glslang_column > 0 ? glslang_column : column_of(unit, expanded_line, token);
    out.push_back(Diagnostic{unit.source.files[o.file], o.line, col, sev, rule, msg});
  }
  replace_bom_errors(unit, out);
  return out;
}

namespace {

// Link messages have no location: "ERROR: Linking fragment stage: Types must match:" then
// indented lines naming the variable. Each goes to the declaration it names.
void parse_link_log(const std::string& log, const std::vector<StageUnit*>& stages, LinkResult& r) {
  StageUnit* last = stages.back();
  std::istringstream in(log);
  std::string line;
  Diagnostic* current = nullptr;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    bool err = line.compare(0, 7, "ERROR: ") == 0, warn = line.compare(0, 9, "WARNING: ") == 0;
    if (err || warn) {
      std::string msg = line.substr(err ? 7 : 9);
      if (msg.find("Linking") != 0) { current = nullptr; continue; }
      size_t colon = msg.find(": ");
      std::string stage_word = msg.substr(8, msg.find(' ', 8) - 8);  // "fragment" in "Linking fragment stage"
      msg = colon == std::string::npos ? msg : msg.substr(colon + 2);
      const StageUnit* named = last;
      for (const StageUnit* s : stages)
        if (stage_word == stage_name(s->stage) || (stage_word == "tessellation" && s->stage == Stage::tess_control))
          named = s;
      const StageUnit& u = *named;
      r.diagnostics.push_back(Diagnostic{u.path, 0, 0, err ? Severity::error : Severity::warning, rule_id::kLink, msg});
      current = &r.diagnostics.back();
      continue;
    }
    if (!current || line.empty()) continue;
    std::string detail = line;
    while (!detail.empty() && (detail.front() == ' ' || detail.front() == '\t')) detail.erase(0, 1);
    if (detail.empty()) continue;
    if (!current->message.empty() && current->message.back() == ':') current->message += " ";
    else current->message += "; ";
    current->message += detail;
    if (current->line == 0) {
      // The variable is named either first ("FragPos: ...") or last inside quotes
      // ("fragment stage: \" vec4 Normal\"").
      std::vector<std::string> names{detail.substr(0, detail.find(':'))};
      if (detail.compare(0, 7, "Block: ") == 0) names.push_back(trim(detail.substr(7)));
      size_t q1 = detail.find('"'), q2 = detail.rfind('"');
      if (q1 != std::string::npos && q2 > q1) {
        std::string quoted = detail.substr(q1 + 1, q2 - q1 - 1);
        size_t e = quoted.find_last_not_of(" []0123456789");
        size_t b = e == std::string::npos ? 0 : quoted.find_last_of(' ', e);
        if (e != std::string::npos) names.push_back(quoted.substr(b == std::string::npos ? 0 : b + 1, e - (b == std::string::npos ? 0 : b + 1) + 1));
      }
      for (const std::string& name : names) {
        for (auto it = stages.rbegin(); it != stages.rend(); ++it) {
          StageUnit* u = *it;
          if (!u->syntax) continue;
          const TranslationUnit& ast = u->syntax->unit;
          const Symbol* d = find_global(ast, name, {Storage::in, Storage::out, Storage::uniform, Storage::varying,
                                                    Storage::attribute});
          if (!d)  // "Block: VS_OUT" names a block by its type
            d = find_block(ast, name, {Storage::in, Storage::out, Storage::uniform, Storage::varying, Storage::buffer});
          if (d) {
            Origin o = u->source.origin(d->loc.line);
            current->file = u->source.files[o.file];
            current->line = o.line;
            current->column = d->loc.column;
            break;
          }
        }
        if (current->line) break;
      }
    }
  }
  if (!r.linked && !has_errors(r.diagnostics))
    r.diagnostics.push_back(make_error(last->path, 0, 0, rule_id::kLink, "glslang could not link the program"));
}

}  // namespace

LinkResult compile_and_link(const std::vector<StageUnit*>& stages, bool link) {
  ensure_glslang_initialized();
  LinkResult r;
  std::vector<const StageUnit*> given(stages.begin(), stages.end());
  GlslangOutcome g = run_glslang(given, link);
  bool all = true;
  for (size_t i = 0; i < stages.size(); ++i) {
    StageUnit& u = *stages[i];
    const GlslangStageOutcome& o = g.stages[i];
    if (!o.reached) {
      // The child died (or stopped) compiling this stage: say so on it, once.
      u.compiled = false;
      all = false;
      bool first = i == 0 || g.stages[i - 1].reached;
      if (first)
        u.compiler.push_back(make_error(u.path, 0, 0, rule_id::kCompile,
                                        "glslang " + (g.failure.empty() ? std::string("stopped") : g.failure) +
                                            " compiling this shader: it was not checked by glslang (the linter's own "
                                            "rules still ran)"));
      continue;
    }
    u.compiled = o.compiled;
    all = all && o.compiled;
    if (o.vulkan_only) {
      // Rejected as OpenGL GLSL, accepted as Vulkan GLSL: say that once instead of relaying
      // errors about push constants and descriptor sets the author never meant for GL.
      u.vulkan_only = true;
      u.compiler.push_back(Diagnostic{u.path, u.scan.version_line, u.scan.version_line ? 1 : 0, Severity::warning,
                                      rule_id::kTarget,
                                      "Vulkan GLSL: glslang accepts this shader for Vulkan, not for OpenGL, so it "
                                      "was not checked as OpenGL GLSL; lint it with --target vulkan"});
      continue;
    }
    for (Diagnostic& d : parse_glslang_log(o.log, u, rule_id::kCompile)) u.compiler.push_back(std::move(d));
    if (!u.compiled && !has_errors(u.compiler))
      u.compiler.push_back(make_error(u.path, 0, 0, rule_id::kCompile, "glslang rejected the shader"));
  }
  if (!link || !all || stages.size() < 2) return r;
  if (!g.failure.empty()) {
    r.diagnostics.push_back(make_error(stages.back()->path, 0, 0, rule_id::kLink,
                                       "glslang " + g.failure + " linking the program: it was not linked"));
    return r;
  }
  r.linked = g.linked;
  parse_link_log(g.link_log, stages, r);
  for (const GlslangUniform& u : g.uniforms) {
    ReflectedUniform ru;
    ru.name = u.name;
    ru.type = glsl::type_from_gl_enum(static_cast<unsigned>(u.gl_type));
    ru.array_size = u.size > 0 ? u.size : 1;
    ru.block = u.block;
    r.uniforms.push_back(ru);
  }
  return r;
}

}  // namespace sc::lint
