// The repair operators that need only the student's own code (a reference, when
// known, prunes them: a factor the reference's statement also has is not taken out).
#include <algorithm>
#include <map>
#include <set>

#include "accuracy/mutator.h"
#include "explain/repair_builder.h"

namespace sc::repair {
namespace {

// The names an expression reads: identifiers, and member paths "light.diffuse".
std::set<std::string> names_of(const std::string& text) {
  std::set<std::string> out;
  const std::vector<Token> t = tokenize(text);
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k].kind != Token::ident) continue;
    out.insert(t[k].text);
    if (k + 2 < t.size() && t[k + 1].text == "." && t[k + 2].kind == Token::ident)
      out.insert(t[k].text + "." + t[k + 2].text);
  }
  return out;
}

// The right-hand sides a colour is computed in: each statement's, or the first
// argument of `vec4(E, 1.0)` when that is the whole right-hand side.
struct Range {
  int statement;
  size_t first, last;
};

// Locals that hold directions, not colours: handed to dot() or reflect(), or made by normalize() or reflect().
std::set<std::string> directions(const Builder& b) {
  std::set<std::string> out;
  const auto& t = b.s.tokens();
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!(b.s.is(i, "dot") || b.s.is(i, "reflect")) || !b.s.is(i + 1, "(")) continue;
    const size_t close = b.s.close_of(i + 1);
    for (size_t k = i + 2; k < close && k < t.size(); ++k)
      if (t[k].kind == Token::ident && b.s.locals().count(t[k].text)) out.insert(t[k].text);
  }
  for (const Statement& s : b.s.statements())
    if (s.has_rhs() && (b.s.is(s.rhs_first, "normalize") || b.s.is(s.rhs_first, "reflect"))) out.insert(s.lhs);
  return out;
}

std::vector<Range> colour_ranges(const Builder& b) {
  std::vector<Range> out;
  const auto& st = b.s.statements();
  const std::set<std::string> dirs = directions(b);
  for (size_t k = 0; k < st.size(); ++k) {
    const Statement& s = st[k];
    if (!s.has_rhs() || s.lhs.empty() || dirs.count(s.lhs)) continue;
    const bool output = b.s.outputs().count(s.lhs) && b.s.outputs().at(s.lhs) == "vec4";
    if (!output && !b.is_vec3(s.lhs)) continue;
    size_t first = s.rhs_first, last = s.rhs_last;
    if (b.s.is(first, "vec4") && b.s.is(first + 1, "(") && b.s.close_of(first + 1) == last) {
      auto args = b.split(first + 2, last - 1, ",");
      if (args.size() >= 2) first = args[0].first, last = args[0].second;
      else continue;
    }
    out.push_back({static_cast<int>(k), first, last});
  }
  return out;
}

// The bracket groups inside [first, last] (not a call's arguments) and the range itself.
std::vector<std::pair<size_t, size_t>> groups(const Builder& b, size_t first, size_t last) {
  std::vector<std::pair<size_t, size_t>> out = {{first, last}};
  for (size_t k = first; k <= last; ++k) {
    if (!b.s.is(k, "(") || (k > 0 && b.s.tokens()[k - 1].kind == Token::ident)) continue;
    const size_t c = b.s.close_of(k);
    if (c <= last && c > k + 1) out.push_back({k + 1, c - 1});
  }
  return out;
}

bool single_primary(const Builder& b, size_t first, size_t last) {
  size_t end;
  return b.primary_starting(first, end) && end == last;
}

std::string wrap(const Builder& b, size_t first, size_t last) {
  const std::string x = b.s.source(first, last);
  return single_primary(b, first, last) ? x : "(" + x + ")";
}

std::set<std::string> reference_names(const Builder& b, int statement) {
  const Statement* rs = b.reference_statement(statement);
  return rs ? b.r->names_in(rs->rhs_first, rs->rhs_last) : std::set<std::string>{};
}

bool reference_has(const Builder& b, const char* word) {
  if (!b.r) return true;
  for (const Token& t : b.r->tokens())
    if (t.text == word) return true;
  return false;
}

}  // namespace

// The name the reference hands reflect() as argument n (`lightDir` of `reflect(-lightDir, norm)`),
// else `fallback`.
std::string reflect_argument(const Builder& b, size_t n, const std::string& fallback) {
  if (!b.r) return fallback;
  const ShaderView& r = *b.r;
  for (size_t i = 0; i + 1 < r.tokens().size(); ++i) {
    if (!r.is(i, "reflect") || !r.is(i + 1, "(")) continue;
    const size_t close = r.close_of(i + 1);
    if (close >= r.tokens().size()) return fallback;
    size_t depth = 0, arg = 0;
    for (size_t k = i + 2; k < close; ++k) {
      if (r.is(k, "(")) ++depth;
      if (r.is(k, ")")) --depth;
      if (depth == 0 && r.is(k, ",")) ++arg;
      else if (arg == n && r.tokens()[k].kind == Token::ident) return r.tokens()[k].text;
    }
    return fallback;
  }
  return fallback;
}

void add_calls(Builder& b) {
  const auto& t = b.s.tokens();
  std::set<std::string> directions;  // locals handed to dot() or reflect()
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!(b.s.is(i, "dot") || b.s.is(i, "reflect")) || !b.s.is(i + 1, "(")) continue;
    const size_t close = b.s.close_of(i + 1);
    if (close >= t.size()) continue;
    if (b.s.is(i, "dot") && reference_has(b, "max") && !(i >= 2 && b.s.is(i - 1, "(") &&
                                                         (b.s.is(i - 2, "max") || b.s.is(i - 2, "clamp"))))
      b.emit_tokens("add-call", i, close, "max(" + b.s.source(i, close) + ", 0.0)", {"max"}, {});
    if (!reference_has(b, "normalize")) continue;
    const auto args = b.split(i + 2, close - 1, ",");
    for (size_t n = 0; n < args.size(); ++n) {
      const auto [f, l] = args[n];
      size_t from = b.s.is(f, "-") ? f + 1 : f;
      if (b.s.is(from, "normalize")) continue;
      if (from == l && b.s.locals().count(t[from].text)) directions.insert(t[from].text);
      // The direction made unit length, as the reference names it (for the term); a name of
      // the student's own in reflect() by the reference's argument in its place.
      std::vector<std::string> added = {"normalize"};
      if (from == l && t[from].kind == Token::ident) {
        std::string name = b.reference_name(t[from].text);
        if (name == t[from].text && b.s.is(i, "reflect") && !(b.r && b.r->declared(name)))
          name = reflect_argument(b, n, name);
        added.push_back(name);
      }
      b.emit_tokens("add-call", from, l, "normalize(" + b.s.source(from, l) + ")", added, {});
    }
  }
  for (const Statement& s : b.s.statements())
    if (directions.count(s.lhs) && s.has_rhs() && !b.s.is(s.rhs_first, "normalize"))
      b.emit_tokens("add-call", s.rhs_first, s.rhs_last, "normalize(" + b.s.source(s.rhs_first, s.rhs_last) + ")",
                    {"normalize"}, {});
}

// A vec3 the student computes and never uses, put back into the sums after it.
void add_terms(Builder& b) {
  for (const auto& [u, type] : b.s.locals()) {
    if (type != "vec3" || b.s.used().count(u)) continue;
    const size_t decl = b.s.declaration_of(u);
    for (const Range& r : colour_ranges(b)) {
      if (r.first <= decl) continue;
      for (auto [f, l] : groups(b, r.first, r.last)) {
        auto terms = b.split(f, l, "+");
        if (terms.size() >= 2) {
          b.emit_tokens("add-term", f, l, b.s.source(f, l) + " + " + u, {u}, {});
          continue;
        }
        // No sum yet: the first vec3 local of the product gains the term.
        for (auto [pf, pl] : b.split(f, l, "*"))
          if (pf == pl && b.s.locals().count(b.s.tokens()[pf].text) && b.is_vec3(b.s.tokens()[pf].text)) {
            b.emit_tokens("add-term", pf, pl, "(" + b.s.source(pf, pl) + " + " + u + ")", {u}, {});
            break;
          }
      }
    }
  }
}

// A local the student computes and never uses, in place of another of its type (spec for diff).
void use_unused_locals(Builder& b) {
  const auto& t = b.s.tokens();
  for (const auto& [u, type] : b.s.locals()) {
    if (b.s.used().count(u)) continue;
    const size_t decl = b.s.declaration_of(u);
    for (size_t i = decl + 1; i < t.size(); ++i) {
      if (t[i].kind != Token::ident || t[i].text == u || (i > 0 && b.s.is(i - 1, ".")) || b.s.is(i + 1, "=")) continue;
      auto it = b.s.locals().find(t[i].text);
      if (it == b.s.locals().end() || it->second != type || b.s.declaration_of(t[i].text) == i) continue;
      b.emit_tokens("use-local", i, i, u, {u}, {t[i].text});
    }
  }
}

// A colour uniform multiplied in where it is missing (objectColor, lightColor, light.diffuse).
void add_factors(Builder& b) {
  const auto colours = b.colour_uniforms();
  for (const Range& r : colour_ranges(b)) {
    const auto names = b.s.names_in(r.first, r.last);
    // A constant output colour (vec3(1.0)): one colour multiplied in only stands in for the product.
    if (names.empty() && b.s.outputs().count(b.s.statements()[static_cast<size_t>(r.statement)].lhs)) continue;
    const auto ref = reference_names(b, r.statement);
    for (const std::string& c : colours) {
      if (names.count(c)) continue;
      // With a reference statement to go by: only what it has, or a colour left unused.
      if (b.reference_statement(r.statement) && !ref.count(c) && b.s.used().count(c)) continue;
      if (b.emit_tokens("add-factor", r.first, r.last, wrap(b, r.first, r.last) + " * " + c, {c}, {}))
        b.last().reused = b.s.used().count(c) > 0;
    }
  }
}

// Brackets around the sum that a colour multiplies: `a + b * c` -> `(a + b) * c`,
// `(a + b) * c + d` -> `(a + b + d) * c`.
void regroup(Builder& b) {
  for (const Range& r : colour_ranges(b)) {
    auto terms = b.split(r.first, r.last, "+");
    if (terms.size() < 2) continue;
    const auto& t = b.s.tokens();
    auto factors_last = b.split(terms.back().first, terms.back().second, "*");
    if (factors_last.size() >= 2 && factors_last.back().first == factors_last.back().second) {
      const size_t c = factors_last.back().first;
      b.emit_tokens("regroup", r.first, r.last,
                    "(" + b.s.source(r.first, factors_last[factors_last.size() - 2].second) + ") * " + t[c].text, {},
                    {});
    }
    auto factors_first = b.split(terms.front().first, terms.front().second, "*");
    if (factors_first.size() >= 2 && factors_first.front().first == factors_first.front().second)
      b.emit_tokens("regroup", r.first, r.last,
                    t[factors_first.front().first].text + " * (" + b.s.source(factors_first[1].first, r.last) + ")",
                    {}, {});
    for (size_t j = 0; j < terms.size(); ++j) {
      auto f = b.split(terms[j].first, terms[j].second, "*");
      if (f.size() != 2 || !b.s.is(f[0].first, "(") || b.s.close_of(f[0].first) != f[0].second) continue;
      std::string others;
      for (size_t k = 0; k < terms.size(); ++k)
        if (k != j) others += " + " + b.s.source(terms[k].first, terms[k].second);
      b.emit_tokens("regroup", r.first, r.last,
                    "(" + b.s.source(f[0].first + 1, f[0].second - 1) + others + ") * " +
                        b.s.source(f[1].first, f[1].second),
                    {}, {});
    }
  }
}

// `+` for `*` between two colours (lightColor + objectColor), `*` or `-` for `+` between two terms.
void operators(Builder& b) {
  const auto& t = b.s.tokens();
  for (const Range& r : colour_ranges(b))
    for (size_t k = r.first + 1; k < r.last; ++k) {
      if (!(b.s.is(k, "+") || b.s.is(k, "*") || b.s.is(k, "-"))) continue;
      if (t[k - 1].kind != Token::ident || t[k + 1].kind != Token::ident) continue;
      const std::string &x = t[k - 1].text, &y = t[k + 1].text;
      if (!b.is_vec3(x) || !b.is_vec3(y) || (k >= 2 && b.s.is(k - 2, "."))) continue;
      const bool uniforms = b.s.uniforms().count(x) && b.s.uniforms().count(y);
      if (b.s.is(k, "+") && uniforms) b.emit_tokens("operator", k, k, "*");
      if (!b.s.is(k, "+") && !uniforms) b.emit_tokens("operator", k, k, "+");
    }
}

// The matrices of a product in another order, or a declared one the product lacks put in.
void matrix_orders(Builder& b) {
  std::vector<std::string> declared;
  for (const auto& [m, type] : b.s.uniforms())
    if (type == "mat4") declared.push_back(m);
  for (const Statement& s : b.s.statements()) {
    if (!s.has_rhs()) continue;
    auto parts = b.split(s.rhs_first, s.rhs_last, "*");
    std::vector<std::string> mats, rest;
    for (auto [f, l] : parts) {
      const std::string x = b.s.source(f, l);
      auto u = b.s.uniforms().find(x);
      if (f == l && u != b.s.uniforms().end() && u->second == "mat4") mats.push_back(x);
      else rest.push_back(x);
    }
    if (mats.empty() || rest.size() > 1) continue;
    auto join = [&](const std::vector<std::string>& m) {
      std::string out;
      for (const std::string& x : m) out += x + " * ";
      return rest.empty() ? out.substr(0, out.size() - 3) : out + rest[0];
    };
    std::vector<std::string> order = mats;
    std::sort(order.begin(), order.end());
    if (mats.size() <= 4)
      do b.emit_tokens("matrix-order", s.rhs_first, s.rhs_last, join(order), {}, {});
      while (std::next_permutation(order.begin(), order.end()));
    for (const std::string& m : declared) {
      if (std::find(mats.begin(), mats.end(), m) != mats.end()) continue;
      for (size_t at = 0; at <= mats.size(); ++at) {
        auto with = mats;
        with.insert(with.begin() + static_cast<long>(at), m);
        b.emit_tokens("insert-matrix", s.rhs_first, s.rhs_last, join(with), {m}, {});
      }
    }
  }
}

// True when `v` defines a function `name` (`vec3 calcLight(...) {`), not only calls it.
bool defines_function(const ShaderView& v, const std::string& name) {
  const auto& t = v.tokens();
  for (size_t k = 1; k + 1 < t.size(); ++k) {
    if (t[k].text != name || t[k - 1].kind != Token::ident || !v.is(k + 1, "(")) continue;
    const size_t close = v.close_of(k + 1);
    if (close + 1 < t.size() && v.is(close + 1, "{")) return true;
  }
  return false;
}

// The mutator's own operators that undo themselves: a subtraction reversed back,
// reflect's sign or arguments, a uniform or a direction swapped back.
void inverse_mutants(Builder& b) {
  static const std::map<std::string, std::string> ops = {{"swap-sub", "reverse-subtraction"},
                                                         {"negate-arg", "negate"},
                                                         {"swap-args", "swap-arguments"},
                                                         {"swap-uniform", "other-uniform"},
                                                         {"swap-direction", "other-direction"}};
  std::vector<Mutant> later;
  for (const Mutant& m : make_mutants(b.s.text())) {
    auto op = ops.find(m.op);
    if (op == ops.end()) continue;
    if (m.op == "swap-uniform" || m.op == "swap-direction") {
      later.push_back(m);
      continue;
    }
    b.emit(op->second, m.begin, m.end, m.after);
  }
  // Swaps are many: with a reference, only those that bring the statement nearer to it.
  for (const Mutant& m : later) {
    int k = -1;
    for (size_t i = 0; i < b.s.tokens().size(); ++i)
      if (b.s.tokens()[i].begin == m.begin) k = b.statement_at(i);
    const auto ref = reference_names(b, k);
    // A uniform handed to a helper function of the student's own (`calcLight(viewPos, n)`):
    // the statement the call sits in cannot be held against the reference's, which has no such call.
    const std::string call = enclosing_call(b.s, m.begin);
    const bool helper_argument = m.op == "swap-uniform" && !call.empty() && defines_function(b.s, call) &&
                                 b.r && !defines_function(*b.r, call) && b.r->declared(m.after);
    if (!helper_argument && b.r && k >= 0 && b.reference_statement(k) && !ref.count(b.reference_name(m.after)))
      continue;
    // A name the reference does not have (a halfway vector) is what the mistake is about.
    std::vector<std::string> foreign;
    if (b.r && !b.r->declared(m.before)) foreign.push_back(m.before);
    b.emit(ops.at(m.op), m.begin, m.end, m.after, {m.after}, foreign);
  }
}

// A constant colour (vec3(1.0)) where a colour uniform belongs; not the whole colour of an
// output (vec4(vec3(1.0), 1.0) is a constant output, which one uniform would only stand in for).
void uniform_for_constant(Builder& b) {
  const auto& t = b.s.tokens();
  const auto colours = b.colour_uniforms();
  std::set<std::pair<size_t, size_t>> whole_output;  // the tokens of each output's whole colour
  for (const Range& r : colour_ranges(b))
    if (b.s.outputs().count(b.s.statements()[static_cast<size_t>(r.statement)].lhs))
      whole_output.insert({r.first, r.last});
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!b.s.is(i, "vec3") || !b.s.is(i + 1, "(")) continue;
    const size_t close = b.s.close_of(i + 1);
    bool constant = close < t.size();
    for (size_t k = i + 2; constant && k < close; ++k) constant = t[k].kind == Token::number || b.s.is(k, ",");
    if (!constant) continue;
    if (whole_output.count({i, close})) continue;
    for (const std::string& c : colours) b.emit_tokens("uniform-for-constant", i, close, c, {c}, {});
  }
}

// mix(a, b, t) where the reference puts the colour together otherwise: the product
// (a) * b (a mix with objectColor) and the sum a + b (a mix of two terms).
void unmix(Builder& b) {
  if (b.r && reference_has(b, "mix")) return;
  const auto& t = b.s.tokens();
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!b.s.is(i, "mix") || !b.s.is(i + 1, "(") || (i > 0 && b.s.is(i - 1, "."))) continue;
    const size_t close = b.s.close_of(i + 1);
    if (close >= t.size()) continue;
    const auto args = b.split(i + 2, close - 1, ",");
    if (args.size() != 3) continue;
    const auto [af, al] = args[0];
    const auto [cf, cl] = args[1];
    b.emit_tokens("unmix", i, close, wrap(b, af, al) + " * " + wrap(b, cf, cl), {}, {"mix"});
    b.emit_tokens("unmix", i, close, "(" + b.s.source(af, al) + " + " + b.s.source(cf, cl) + ")", {}, {"mix"});
  }
}

// A statement too many: one that changes a value already made (`result *= objectColor;`,
// `diff *= diff;`, `viewDir = -viewDir;`) where the reference has no such statement.
void remove_statements(Builder& b) {
  const auto& st = b.s.statements();
  std::map<std::string, int> theirs;  // statements per assigned name, the reference's
  if (b.r)
    for (const Statement& x : b.r->statements()) ++theirs[x.lhs];
  std::set<std::string> assigned;
  for (size_t k = 0; k < st.size(); ++k) {
    const Statement& x = st[k];
    const bool again = !x.lhs.empty() && x.type.empty() && (x.op != "=" || assigned.count(x.lhs));
    if (!x.lhs.empty()) assigned.insert(x.lhs);
    if (!again || !x.has_rhs()) continue;
    int mine = 0;
    for (const Statement& y : st) mine += y.lhs == x.lhs;
    if (b.r && mine <= theirs[b.reference_name(x.lhs)]) continue;  // the reference makes it in as many steps
    std::set<std::string> gone = b.s.names_in(x.rhs_first, x.rhs_last);
    b.emit_tokens("remove-statement", x.first, x.last, "", {}, std::vector<std::string>(gone.begin(), gone.end()));
  }
}

// pow()'s base and exponent exchanged (`pow(32.0, cosAlpha)`).
void swap_pow_arguments(Builder& b) {
  const auto& t = b.s.tokens();
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!b.s.is(i, "pow") || !b.s.is(i + 1, "(")) continue;
    const size_t close = b.s.close_of(i + 1);
    if (close >= t.size()) continue;
    const auto args = b.split(i + 2, close - 1, ",");
    if (args.size() != 2) continue;
    b.emit_tokens("swap-arguments", i + 2, close - 1,
                  b.s.source(args[1].first, args[1].second) + ", " + b.s.source(args[0].first, args[0].second),
                  {"pow"}, {});
  }
}

// A vec3's components reordered (`objectColor.bgr`, `aNormal.xzy`): the swizzle taken out.
void remove_swizzles(Builder& b) {
  const auto& t = b.s.tokens();
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    if (t[i].kind != Token::ident || !b.s.is(i + 1, ".") || t[i + 2].kind != Token::ident) continue;
    const std::string& sw = t[i + 2].text;
    if (sw.size() != 3 || sw == "xyz" || sw == "rgb" || sw == "stp" || !b.is_vec3(t[i].text) ||
        sw.find_first_not_of("xyzrgbstp") != std::string::npos || (i > 0 && b.s.is(i - 1, ".")))
      continue;
    b.emit_tokens("remove-swizzle", i, i + 2, t[i].text, {}, {b.reference_name(t[i].text)});
  }
}

// One term, factor, call, minus or divisor too many (the mutator's drop operators,
// applied to the student's code); with a reference, only what its statement lacks.
void removals(Builder& b) {
  static const std::map<std::string, std::string> ops = {
      {"drop-term", "remove-term"}, {"drop-factor", "remove-factor"}, {"drop-call", "remove-call"}};
  const auto& t = b.s.tokens();
  for (const Mutant& m : make_mutants(b.s.text())) {
    auto op = ops.find(m.op);
    if (op == ops.end()) continue;
    size_t first = t.size();
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i].begin == m.begin) first = i;
    if (first >= t.size()) continue;
    size_t last = first;
    while (last + 1 < t.size() && t[last + 1].end <= m.end) ++last;
    std::set<std::string> gone = b.s.names_in(first, last);
    for (const std::string& n : names_of(m.after)) gone.erase(n);
    const int k = b.statement_at(first);
    if (b.r && b.reference_statement(k)) {
      const auto ref = reference_names(b, k);
      const Statement* rs = b.reference_statement(k);
      const std::string rtext = b.r->source(rs->rhs_first, rs->rhs_last);
      bool all_there = !gone.empty();
      for (const std::string& n : gone)
        all_there = all_there && (ref.count(b.reference_name(n)) || rtext.find(n + "(") != std::string::npos);
      if (all_there) continue;
    }
    b.emit(op->second, m.begin, m.end, m.after, {}, std::vector<std::string>(gone.begin(), gone.end()));
  }
  remove_statements(b);
  for (size_t i = 1; i + 1 < t.size(); ++i) {
    const bool unary = b.s.is(i, "-") && (t[i - 1].kind == Token::punct && !b.s.is(i - 1, ")") && !b.s.is(i - 1, "]"));
    size_t last;
    if (unary && b.primary_starting(i + 1, last)) b.emit_tokens("remove-negation", i, i, "", {}, {"-"});
    if (b.s.is(i, "/") && b.primary_starting(i + 1, last)) b.emit_tokens("remove-divisor", i, last, "", {}, {});
  }
}

}  // namespace sc::repair

namespace sc::repair {
namespace {

// A statement's tokens as one key: copies match token for token, whatever their spacing.
std::string statement_key(const ShaderView& s, const Statement& st) {
  std::string key;
  for (size_t k = st.first; k <= st.last; ++k) key += s.tokens()[k].text + '\x1f';
  return key;
}

// The token at whose start `offset` lies (an insertion's place), or tokens().size(); tokens are
// in source order, so a binary search (every repair asks, up to a few thousand of them).
size_t token_starting_at(const ShaderView& s, size_t offset) {
  const auto& t = s.tokens();
  auto it = std::lower_bound(t.begin(), t.end(), offset, [](const Token& x, size_t o) { return x.begin < o; });
  return it != t.end() && it->begin == offset ? static_cast<size_t>(it - t.begin()) : t.size();
}

size_t token_ending_at(const ShaderView& s, size_t offset) {
  const auto& t = s.tokens();
  auto it = std::lower_bound(t.begin(), t.end(), offset, [](const Token& x, size_t o) { return x.end < o; });
  return it != t.end() && it->end == offset ? static_cast<size_t>(it - t.begin()) : t.size();
}

}  // namespace

std::vector<Repair> with_copies(const ShaderView& s, std::vector<Repair> repairs) {
  const auto& st = s.statements();
  const auto& t = s.tokens();
  std::map<std::string, std::vector<size_t>> alike;  // statement key -> the statements so written
  for (size_t k = 0; k < st.size(); ++k) alike[statement_key(s, st[k])].push_back(k);
  std::set<std::string> seen;
  for (const Repair& r : repairs) seen.insert(r.text);
  std::vector<Repair> out;
  out.reserve(repairs.size());
  for (Repair& r : repairs) {
    out.push_back(r);
    if (!r.one_range) continue;
    // The edit's tokens inside its statement: [first, last], or an insertion before `first`.
    const size_t first = token_starting_at(s, r.begin);
    const bool insertion = r.begin == r.end;
    const size_t last = insertion ? first : token_ending_at(s, r.end);
    if (first >= t.size() || last >= t.size() || last < first) continue;
    size_t home = st.size();
    for (size_t k = 0; k < st.size(); ++k)
      if (st[k].first <= first && last <= st[k].last) home = k;
    if (home == st.size()) continue;
    const std::vector<size_t>& copies = alike[statement_key(s, st[home])];
    if (copies.size() < 2) continue;
    Repair every = r;
    every.one_range = false;
    every.text.clear();
    size_t from = 0;
    for (size_t c : copies) {  // in source order: statements do not overlap
      const size_t f = st[c].first + (first - st[home].first);
      const size_t b = t[f].begin;
      const size_t e = insertion ? b : t[st[c].first + (last - st[home].first)].end;
      every.text += s.text().substr(from, b - from) + r.replacement;
      from = e;
      if (c != home) every.copies.push_back(b);
    }
    every.text += s.text().substr(from);
    if (seen.insert(every.text).second) out.push_back(std::move(every));
  }
  return out;
}

}  // namespace sc::repair
