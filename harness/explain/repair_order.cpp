// The order repairs are tried in (likelier) and what it is measured by: the distance of a
// shader's token counts to the reference's. Also the `#define NAME NUMBER` constants a
// student keeps values in, which the mutator's tokens (directives skipped) do not see.
#include <cctype>
#include <cstdlib>

#include "core/glsl_lexer.h"
#include "explain/repair_builder.h"

namespace sc {

std::vector<DefinedConstant> defined_constants(const std::string& text) {
  std::vector<DefinedConstant> out;
  if (text.find("define") == std::string::npos) return out;  // most shaders: no lexing again
  const glsl::LexedText lexed = glsl::lex(text);
  for (const glsl::Directive& d : lexed.directives) {
    if (d.name != "define" || d.last != d.first + 4) continue;  // '#', define, NAME, NUMBER
    const glsl::Token &name = lexed.tokens[d.first + 2], &value = lexed.tokens[d.first + 3];
    if (name.kind != glsl::TokenKind::identifier || value.kind != glsl::TokenKind::number) continue;
    out.push_back({name.text, value.text, value.begin, value.end});
  }
  return out;
}

namespace repair {

int distance(const std::map<std::string, int>& a, const std::map<std::string, int>& b) {
  int d = 0;
  for (const auto& [k, n] : a) {
    auto it = b.find(k);
    d += std::abs(n - (it == b.end() ? 0 : it->second));
  }
  for (const auto& [k, n] : b)
    if (!a.count(k)) d += n;
  return d;
}

// A shader's tokens counted, the student's local names written as the reference's.
// The values of `#define NAME NUMBER` count as code too (a constant kept in a macro is
// still the constant), though the mutator's tokens skip directives.
std::map<std::string, int> token_counts(const std::string& text, const std::map<std::string, std::string>& names) {
  std::map<std::string, int> out;
  for (const Token& t : tokenize(text)) {
    auto it = names.find(t.text);
    ++out[it == names.end() ? t.text : it->second];
  }
  for (const DefinedConstant& d : defined_constants(text)) ++out[d.value];
  return out;
}

namespace {

bool is_name(const std::string& token) {
  return !token.empty() && (std::isalpha(static_cast<unsigned char>(token[0])) || token[0] == '_');
}

}  // namespace

// distance() over names alone: which names a shader uses says more about what it computes
// than its operators do.
int names_distance(const std::map<std::string, int>& a, const std::map<std::string, int>& b) {
  std::map<std::string, int> x, y;
  for (const auto& [k, n] : a)
    if (is_name(k)) x[k] = n;
  for (const auto& [k, n] : b)
    if (is_name(k)) y[k] = n;
  return distance(x, y);
}

}  // namespace repair

bool likelier(const Repair& x, const Repair& y) {
  auto rank = [](const Repair& r) { return r.closer < 0 ? 0 : r.closer == 0 ? 1 : 2; };
  if (rank(x) != rank(y)) return rank(x) < rank(y);
  if (x.size != y.size) return x.size < y.size;
  return x.names_closer < y.names_closer;
}

}  // namespace sc
