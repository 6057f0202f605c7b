#include "accuracy/mutator_operators.h"

#include <cstdlib>
#include <map>
#include <set>

namespace sc {
namespace {

class Mistakes {
 public:
  Mistakes(const std::string& src, const std::vector<Token>& t, const MutantEmitter& emit)
      : src_(src), t_(t), emit_(emit) {
    collect();
  }

  void run() {
    for (size_t i = 0; i < t_.size(); ++i) {
      drop_factor(i);
      const_vector(i);
      exponent(i);
      view_space(i);
      add_normalize(i);
      clamp_sum(i);
    }
  }

 private:
  bool is(size_t i, const char* text) const { return i < t_.size() && t_[i].text == text; }
  std::string text(size_t first, size_t last) const { return src_.substr(t_[first].begin, t_[last].end - t_[first].begin); }

  size_t close_of(size_t open) const {
    int depth = 0;
    for (size_t k = open; k < t_.size(); ++k) {
      const std::string& x = t_[k].text;
      if (x == "(" || x == "[") ++depth;
      if (x == ")" || x == "]") {
        if (--depth == 0) return k;
      }
    }
    return t_.size();
  }
  size_t open_of(size_t close) const {
    int depth = 0;
    for (size_t k = close + 1; k-- > 0;) {
      const std::string& x = t_[k].text;
      if (x == ")" || x == "]") ++depth;
      if (x == "(" || x == "[") {
        if (--depth == 0) return k;
      }
    }
    return t_.size();
  }

  // A primary ending at k (identifier, member chain, call, literal, group): its first token.
  bool primary_ending(size_t k, size_t& first) const {
    if (k >= t_.size()) return false;
    if (is(k, ")")) {
      size_t o = open_of(k);
      if (o >= t_.size()) return false;
      first = (o > 0 && t_[o - 1].kind == Token::ident) ? o - 1 : o;
      return true;
    }
    if (t_[k].kind == Token::number) return first = k, true;
    if (t_[k].kind != Token::ident) return false;
    first = k;
    while (first >= 2 && is(first - 1, ".") && t_[first - 2].kind == Token::ident) first -= 2;
    return true;
  }
  // A primary starting at k: its last token.
  bool primary_starting(size_t k, size_t& last) const {
    if (k >= t_.size()) return false;
    if (t_[k].kind == Token::number) return last = k, true;
    if (is(k, "(")) return last = close_of(k), last < t_.size();
    if (t_[k].kind != Token::ident) return false;
    if (is(k + 1, "(")) return last = close_of(k + 1), last < t_.size();
    last = k;
    while (is(last + 1, ".") && last + 2 < t_.size() && t_[last + 2].kind == Token::ident) last += 2;
    return true;
  }

  void collect() {
    for (size_t i = 0; i + 3 < t_.size(); ++i) {
      if (is(i, "uniform") && is(i + 1, "vec3") && t_[i + 2].kind == Token::ident && is(i + 3, ";"))
        vec3_uniforms_.insert(t_[i + 2].text), decl_.insert(i + 2);
      if (is(i, "uniform") && is(i + 1, "mat4") && is(i + 2, "view")) has_view_ = true;
      if (is(i, "struct") && t_[i + 1].kind == Token::ident) {
        // struct S { vec3 m; ... };  uniform S s;  -> s.m are vec3 uniforms too
        size_t open = i + 2, close = open;
        while (close < t_.size() && !is(close, "}")) ++close;
        std::vector<std::string> members;
        for (size_t k = open; k + 2 < close; ++k)
          if (is(k, "vec3") && t_[k + 1].kind == Token::ident && is(k + 2, ";")) members.push_back(t_[k + 1].text);
        structs_[t_[i + 1].text] = members;
      }
      // vec3 x = normalize(...);  -> x is unit length
      if (is(i, "vec3") && t_[i + 1].kind == Token::ident && is(i + 2, "=") && is(i + 3, "normalize")) {
        size_t close = close_of(i + 4);
        if (close + 1 < t_.size() && is(close + 1, ";")) unit_.push_back({t_[i + 1].text, close + 1});
        decl_.insert(i + 1);
      }
    }
    for (size_t i = 0; i + 3 < t_.size(); ++i)
      if (is(i, "uniform") && structs_.count(t_[i + 1].text) && t_[i + 2].kind == Token::ident && is(i + 3, ";"))
        for (const std::string& m : structs_[t_[i + 1].text]) vec3_uniforms_.insert(t_[i + 2].text + "." + m);
  }

  bool in_declaration(size_t i) const {
    return decl_.count(i) || (i > 0 && (is(i - 1, "uniform") || t_[i - 1].kind == Token::ident)) ||
           (i + 1 < t_.size() && is(i + 1, ";") && i > 0 && t_[i - 1].kind == Token::ident);
  }

  // drop-factor: `a * b` -> `b` and -> `a`, for each `*` between two primaries.
  void drop_factor(size_t i) {
    if (!is(i, "*") || i == 0) return;
    size_t lf, rl;
    if (!primary_ending(i - 1, lf) || !primary_starting(i + 1, rl)) return;
    if (lf > 0 && (is(lf - 1, ".") || is(lf - 1, "/"))) return;
    emit_("drop-factor", lf, t_[lf].begin, t_[rl].end, text(i + 1, rl), "");  // the left factor left out
    emit_("drop-factor", lf, t_[lf].begin, t_[rl].end, text(lf, i - 1), "");  // the right factor left out
  }

  // const-vector: a vec3 uniform read as white.
  void const_vector(size_t i) {
    if (t_[i].kind != Token::ident || in_declaration(i) || (i > 0 && is(i - 1, "."))) return;
    std::string name = t_[i].text;
    size_t last = i;
    if (is(i + 1, ".") && i + 2 < t_.size()) name += "." + t_[i + 2].text, last = i + 2;
    if (!vec3_uniforms_.count(name)) return;
    emit_("const-vector", i, t_[i].begin, t_[last].end, "vec3(1.0)", "");
  }

  // exponent: pow(b, e) with a hard-coded 32, or twice / half the exponent.
  void exponent(size_t i) {
    if (!is(i, "pow") || !is(i + 1, "(")) return;
    size_t close = close_of(i + 1);
    if (close >= t_.size()) return;
    int depth = 0;
    size_t comma = t_.size();
    for (size_t k = i + 2; k < close; ++k) {
      if (is(k, "(") || is(k, "[")) ++depth;
      if (is(k, ")") || is(k, "]")) --depth;
      if (depth == 0 && is(k, ",")) comma = k;
    }
    if (comma >= close || comma + 1 >= close) return;
    const std::string e = text(comma + 1, close - 1);
    const size_t b = t_[comma + 1].begin, end = t_[close - 1].end;
    bool literal = comma + 2 == close && t_[comma + 1].kind == Token::number;
    if (!(literal && std::strtod(e.c_str(), nullptr) == 32.0)) emit_("exponent", comma + 1, b, end, "32.0", "");
    emit_("exponent", comma + 1, b, end, "(" + e + ") * 2.0", "");
    emit_("exponent", comma + 1, b, end, "(" + e + ") * 0.5", "");
  }

  // view-space: `model * p` where the shader has `view`: the position lands in view space.
  void view_space(size_t i) {
    if (!has_view_ || !is(i, "model") || !is(i + 1, "*") || in_declaration(i)) return;
    if (i > 0 && is(i - 1, "*")) return;  // already view * model (gl_Position)
    emit_("view-space", i, t_[i].begin, t_[i].begin, "view * ", "");
  }

  // add-normalize: normalize(x) where x = normalize(...) already.
  void add_normalize(size_t i) {
    if (t_[i].kind != Token::ident || decl_.count(i) || (i > 0 && is(i - 1, "."))) return;
    for (const auto& [name, from] : unit_) {
      if (name != t_[i].text || i <= from) continue;
      emit_("add-normalize", i, t_[i].begin, t_[i].end, "normalize(" + name + ")",
            "'" + name + "' is already normalize()d, and normalize of a unit vector is the same vector (to the "
            "last bit or one rounding step, far below 1/255): no camera, model, light or value can show it");
    }
  }

  // clamp-sum: a parenthesised sum, or an assignment's whole sum, clamped to [0, 1].
  void clamp_sum(size_t i) {
    if (!is(i, "(") || (i > 0 && t_[i - 1].kind == Token::ident)) return;  // a group, not a call
    size_t close = close_of(i);
    if (close >= t_.size()) return;
    int depth = 0;
    bool plus = false;
    for (size_t k = i + 1; k < close; ++k) {
      if (is(k, "(") || is(k, "[")) ++depth;
      if (is(k, ")") || is(k, "]")) --depth;
      if (depth == 0 && (is(k, ",") || is(k, "?"))) return;
      if (depth == 0 && is(k, "+")) plus = true;
    }
    if (!plus) return;
    emit_("clamp-sum", i, t_[i].begin, t_[close].end, "clamp(" + text(i + 1, close - 1) + ", 0.0, 1.0)", "");
  }

  const std::string& src_;
  const std::vector<Token>& t_;
  const MutantEmitter& emit_;
  std::set<std::string> vec3_uniforms_;
  std::map<std::string, std::vector<std::string>> structs_;
  std::vector<std::pair<std::string, size_t>> unit_;  // normalize()d locals, end of declaration
  std::set<size_t> decl_;
  bool has_view_ = false;
};

}  // namespace

void student_mistakes(const std::string& source, const std::vector<Token>& tokens, const MutantEmitter& emit) {
  Mistakes(source, tokens, emit).run();
}

}  // namespace sc
