#include "render/uniform_arrays.h"

#include <cstdlib>
#include <map>

#include "core/glsl_lexer.h"

namespace sc {
namespace {

bool small_int(const std::string& s, int& out) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  out = std::atoi(s.c_str());
  return true;
}

void scan(const std::string& text, DeclaredArrays& out) {
  const glsl::LexedText lexed = glsl::lex(text);
  const std::vector<glsl::Token>& t = lexed.tokens;
  std::map<std::string, int> constants;  // #define N 4, const int N = 4;
  for (const glsl::Directive& d : lexed.directives) {
    int v;
    if (d.name == "define" && d.last - d.first == 4 && t[d.first + 2].kind == glsl::TokenKind::identifier &&
        small_int(t[d.first + 3].text, v))
      constants[t[d.first + 2].text] = v;
  }
  std::vector<const glsl::Token*> code;
  for (const glsl::Token& k : t)
    if (!k.directive) code.push_back(&k);
  auto is = [&](size_t i, const char* s) { return i < code.size() && code[i]->text == s; };
  auto size_of = [&](size_t i, DeclaredArray& a) {  // code[i] is the size token, code[i + 1] must be ']'
    if (i >= code.size() || !is(i + 1, "]")) return false;
    int v;
    if (small_int(code[i]->text, v)) {
      a = {v, code[i]->text};
      return true;
    }
    auto c = constants.find(code[i]->text);
    if (c == constants.end()) return false;
    a = {c->second, code[i]->text};
    return true;
  };
  for (size_t i = 0; i + 4 < code.size(); ++i) {
    if (is(i, "const") && is(i + 1, "int") && code[i + 2]->kind == glsl::TokenKind::identifier && is(i + 3, "=")) {
      int v;
      if (small_int(code[i + 4]->text, v) && is(i + 5, ";")) constants[code[i + 2]->text] = v;
      continue;
    }
    if (!is(i, "uniform")) continue;
    // uniform [precision] TYPE NAME [ SIZE ] ;   or   uniform TYPE [ SIZE ] NAME ;
    size_t k = i + 1;
    if (is(k, "highp") || is(k, "mediump") || is(k, "lowp")) ++k;
    if (k + 1 >= code.size() || code[k]->kind != glsl::TokenKind::identifier) continue;
    DeclaredArray a;
    if (code[k + 1]->kind == glsl::TokenKind::identifier && is(k + 2, "[") && size_of(k + 3, a))
      out[code[k + 1]->text] = a;
    else if (is(k + 1, "[") && size_of(k + 2, a) && k + 4 < code.size() &&
             code[k + 4]->kind == glsl::TokenKind::identifier)
      out[code[k + 4]->text] = a;
  }
}

}  // namespace

DeclaredArrays declared_uniform_arrays(const std::string& vertex_text, const std::string& fragment_text) {
  DeclaredArrays out;
  scan(vertex_text, out);
  scan(fragment_text, out);
  return out;
}

}  // namespace sc
