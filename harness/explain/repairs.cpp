#include "explain/repairs.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "explain/repair_builder.h"

namespace sc {

namespace repair {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

// The call an offset sits in: "reflect", "pow-exponent" (pow's second argument), ... or "".
std::string enclosing_call(const ShaderView& v, size_t offset) {
  const auto& t = v.tokens();
  std::string best;
  size_t best_open = 0;
  for (size_t k = 0; k + 1 < t.size(); ++k) {
    if (t[k].kind != Token::ident || !v.is(k + 1, "(")) continue;
    const size_t close = v.close_of(k + 1);
    if (close >= t.size() || t[k + 1].end > offset || t[close].begin < offset) continue;
    if (best.empty() || k + 1 > best_open) {
      best_open = k + 1;
      best = t[k].text;
      if (best == "pow") {
        int depth = 0;
        for (size_t j = k + 2; j < close; ++j) {
          if (v.is(j, "(") || v.is(j, "[")) ++depth;
          if (v.is(j, ")") || v.is(j, "]")) --depth;
          if (depth == 0 && v.is(j, ",") && t[j].begin < offset) best = "pow-exponent";
        }
      }
    }
  }
  return best;
}

Builder::Builder(const ShaderView& student, const ShaderView* reference, size_t limit)
    : s(student), r(reference), limit_(limit), defines_(defined_constants(student.text())) {
  if (r) a = align(s, *r);
}

bool Builder::emit(const std::string& op, size_t begin, size_t end, const std::string& replacement,
                   std::vector<std::string> added, std::vector<std::string> removed) {
  if (end < begin || end > s.text().size()) return false;
  return emit_text(op, begin, end, replacement, s.text().substr(0, begin) + replacement + s.text().substr(end),
            std::move(added), std::move(removed), true);
}

bool Builder::emit_text(const std::string& op, size_t begin, size_t end, const std::string& replacement,
                        std::string text, std::vector<std::string> added, std::vector<std::string> removed,
                        bool one_range) {
  if (full() || text == s.text() || !seen_.insert(text).second) return false;
  Repair rp;
  rp.op = op;
  rp.begin = begin, rp.end = end;
  rp.replacement = replacement;
  rp.text = std::move(text);
  rp.added = std::move(added), rp.removed = std::move(removed);
  std::string declared;  // the name a declaration the edit is in gives its value to
  for (const DefinedConstant& d : defines_)
    if (d.begin <= begin && end <= d.end) declared = rp.assigns = d.name;
  for (size_t k = 0; k < s.tokens().size() && declared.empty(); ++k)
    if (s.tokens()[k].begin >= begin) {
      const int st = statement_at(k);
      rp.assigns = assigns(st);
      declared = st >= 0 ? s.statements()[static_cast<size_t>(st)].lhs : global_declared(k);
      if (st < 0) rp.assigns = declared;
      // What a function returns is what the function is for (`return 2.0 * nl * N - L;` in
      // `vec3 reflectOwn(...)` is the reflection).
      size_t from = k;
      while (from > 0 && !s.is(from - 1, ";") && !s.is(from - 1, "{") && !s.is(from - 1, "}")) --from;
      if (rp.assigns.empty() && s.is(from, "return")) rp.assigns = function_at(k);
      break;
    }
  rp.inside = enclosing_call(s, begin);
  // A value given a name first (`const float SHININESS = 256.0;`, `float e = 64.0;`) and
  // used as pow()'s exponent is the exponent, as if it were written there.
  if (rp.inside.empty() && !declared.empty() && used_as_exponent(declared)) rp.inside = "pow-exponent";
  rp.one_range = one_range;
  out_.push_back(std::move(rp));
  return true;
}

std::string Builder::global_declared(size_t k) const {
  const auto& t = s.tokens();
  int depth = 0;
  for (size_t j = 0; j < k && j < t.size(); ++j) depth += s.is(j, "{") ? 1 : s.is(j, "}") ? -1 : 0;
  if (depth != 0) return "";
  size_t b = k;
  while (b > 0 && !s.is(b - 1, ";") && !s.is(b - 1, "}")) --b;
  for (size_t j = b; j < k && j + 1 < t.size(); ++j)
    if (t[j].kind == Token::ident && s.is(j + 1, "=")) return t[j].text;
  return "";
}

std::string Builder::function_at(size_t k) const {
  const auto& t = s.tokens();
  int depth = 0;
  for (size_t j = k; j-- > 0;) {
    if (s.is(j, "}")) ++depth;
    if (!s.is(j, "{")) continue;
    if (depth-- > 0) continue;
    if (j == 0 || !s.is(j - 1, ")")) return "";
    const size_t open = s.open_of(j - 1);
    return open > 0 && open < t.size() && t[open - 1].kind == Token::ident ? t[open - 1].text : "";
  }
  return "";
}

bool Builder::used_as_exponent(const std::string& name) const {
  if (!exponents_made_) {  // once: a name that is the whole of some pow()'s second argument
    exponents_made_ = true;
    const auto& t = s.tokens();
    for (size_t i = 0; i + 1 < t.size(); ++i) {
      if (!s.is(i, "pow") || !s.is(i + 1, "(")) continue;
      const size_t close = s.close_of(i + 1);
      if (close >= t.size()) continue;
      const auto args = split(i + 2, close - 1, ",");
      if (args.size() == 2 && args[1].first == args[1].second && t[args[1].first].kind == Token::ident)
        exponents_.insert(t[args[1].first].text);
    }
  }
  return exponents_.count(name) > 0;
}

int Builder::statement_at(size_t i) const {
  const auto& st = s.statements();
  for (size_t k = 0; k < st.size(); ++k)
    if (st[k].first <= i && i <= st[k].last) return static_cast<int>(k);
  return -1;
}

const Statement* Builder::reference_statement(int k) const {
  if (!r || k < 0) return nullptr;
  for (size_t j = 0; j < a.student_statement.size(); ++j)
    if (a.student_statement[j] == k) {
      const Statement& rs = r->statements()[j];
      if (rs.lhs == reference_name(s.statements()[static_cast<size_t>(k)].lhs)) return &rs;
    }
  return nullptr;
}

std::string Builder::reference_name(const std::string& n) const {
  auto it = a.to_reference.find(n);
  return it == a.to_reference.end() ? n : it->second;
}

std::string Builder::assigns(int k) const {
  return k < 0 ? "" : reference_name(s.statements()[static_cast<size_t>(k)].lhs);
}

bool Builder::primary_ending(size_t k, size_t& first) const {
  const auto& t = s.tokens();
  if (k >= t.size()) return false;
  if (s.is(k, ")")) {
    size_t o = s.open_of(k);
    if (o >= t.size()) return false;
    first = (o > 0 && t[o - 1].kind == Token::ident) ? o - 1 : o;
    return true;
  }
  if (t[k].kind == Token::number) return first = k, true;
  if (t[k].kind != Token::ident) return false;
  first = k;
  while (first >= 2 && s.is(first - 1, ".") && (t[first - 2].kind == Token::ident || s.is(first - 2, ")"))) {
    if (s.is(first - 2, ")")) return primary_ending(first - 2, first);
    first -= 2;
  }
  return true;
}

bool Builder::primary_starting(size_t k, size_t& last) const {
  const auto& t = s.tokens();
  if (k >= t.size()) return false;
  if (t[k].kind == Token::number) return last = k, true;
  if (s.is(k, "(")) last = s.close_of(k);
  else if (t[k].kind != Token::ident) return false;
  else if (s.is(k + 1, "(")) last = s.close_of(k + 1);
  else last = k;
  if (last >= t.size()) return false;
  while (s.is(last + 1, ".") && last + 2 < t.size() && t[last + 2].kind == Token::ident) last += 2;
  return true;
}

std::vector<std::pair<size_t, size_t>> Builder::split(size_t first, size_t last, const char* sep) const {
  std::vector<std::pair<size_t, size_t>> parts;
  if (first > last) return parts;
  int depth = 0;
  size_t start = first;
  for (size_t k = first; k <= last; ++k) {
    if (s.is(k, "(") || s.is(k, "[")) ++depth;
    if (s.is(k, ")") || s.is(k, "]")) --depth;
    // A unary sign (after an operator or at the start) separates nothing.
    if (depth == 0 && s.is(k, sep) && k > start) parts.push_back({start, k - 1}), start = k + 1;
  }
  if (start <= last) parts.push_back({start, last});
  return parts;
}

std::vector<std::string> Builder::colour_uniforms() const {
  std::vector<std::string> out;
  for (const auto& [name, type] : s.uniforms()) {
    const std::string n = lower(name);
    if (type == "vec3" && n.find("pos") == std::string::npos && n.find("dir") == std::string::npos)
      out.push_back(name);
  }
  return out;
}

std::vector<std::string> Builder::locals_before(size_t i, const std::string& type) const {
  std::vector<std::string> out;
  for (const auto& [name, t] : s.locals())
    if ((type.empty() || t == type) && s.declaration_of(name) < i) out.push_back(name);
  return out;
}

bool Builder::is_vec3(const std::string& name) const {
  auto l = s.locals().find(name);
  if (l != s.locals().end()) return l->second == "vec3";
  auto u = s.uniforms().find(name);
  if (u != s.uniforms().end()) return u->second == "vec3";
  auto in = s.inputs().find(name);
  return in != s.inputs().end() && in->second == "vec3";
}

namespace {

// Where the student's right-hand side differs from `whole` (the reference's, in the student's
// names): the student's tokens [sf, sl] and what goes there (`mine`, "" for a deletion; the whole
// right-hand side for an insertion, so the student sees where), with the reference's names it reads.
bool differing_part(const Builder& b, const Statement& ss, const std::string& whole, size_t& sf, size_t& sl,
                    std::string& mine, std::set<std::string>& names) {
  const std::vector<Token> w = tokenize(whole);
  const auto& t = b.s.tokens();
  size_t p = 0, q = 0;
  const size_t n = ss.rhs_last - ss.rhs_first + 1;
  while (p < n && p < w.size() && t[ss.rhs_first + p].text == w[p].text) ++p;
  while (q < n - p && q < w.size() - p && t[ss.rhs_last - q].text == w[w.size() - 1 - q].text) ++q;
  if (p == n && p == w.size()) return false;  // equal
  sf = ss.rhs_first, sl = ss.rhs_last, mine = whole;
  if (p + q < n) {  // not an insertion: only the part that differs
    sf += p, sl -= q;
    mine = p + q < w.size() ? whole.substr(w[p].begin, w[w.size() - 1 - q].end - w[p].begin) : "";
  }
  names.clear();
  const std::vector<Token> put = tokenize(mine);
  for (size_t k = 0; k < put.size(); ++k) {
    if (put[k].kind != Token::ident || (k > 0 && put[k - 1].text == ".")) continue;
    const std::string path = k + 2 < put.size() && put[k + 1].text == "." ? put[k].text + "." + put[k + 2].text : "";
    if (!path.empty() && b.s.uniforms().count(path)) names.insert(path);
    else if (b.s.declared(put[k].text) && !(k + 1 < put.size() && put[k + 1].text == "("))
      names.insert(b.reference_name(put[k].text));
  }
  return true;
}

}  // namespace

// The student's statement, made the reference's where the two differ: the smallest
// run of tokens that differs is replaced (an insertion or a deletion shows the whole
// right-hand side, so the student sees where).
void restore_statements(Builder& b) {
  if (!b.r) return;
  const auto& st = b.s.statements();
  for (size_t k = 0; k < st.size(); ++k) {
    const Statement* rs = b.reference_statement(static_cast<int>(k));
    const Statement& ss = st[k];
    if (!rs || !ss.has_rhs() || !rs->has_rhs() || ss.op != rs->op) continue;
    const auto& t = b.s.tokens();
    const auto& rt = b.r->tokens();
    auto same = [&](size_t i, size_t j) {
      return b.reference_name(t[i].text) == rt[j].text || (i > 0 && b.s.is(i - 1, ".") && t[i].text == rt[j].text);
    };
    size_t sf = ss.rhs_first, sl = ss.rhs_last, rf = rs->rhs_first, rl = rs->rhs_last;
    while (sf <= sl && rf <= rl && same(sf, rf)) ++sf, ++rf;
    while (sl >= sf && rl >= rf && sl > 0 && rl > 0 && same(sl, rl)) --sl, --rl;
    if (sf > sl && rf > rl) continue;  // equal
    if (sf > sl) {
      // An insertion: shown with the innermost bracket group around it (else the
      // whole right-hand side), so the student sees where it goes.
      size_t gf = ss.rhs_first, gl = ss.rhs_last;
      for (size_t k = ss.rhs_first; k <= ss.rhs_last; ++k) {
        if (!b.s.is(k, "(")) continue;
        const size_t c = b.s.close_of(k);
        if (k < sf && c >= sf && c <= ss.rhs_last && c - k < gl - gf + 2) gf = k, gl = c;
      }
      rf -= sf - gf, rl += gl - sl;
      sf = gf, sl = gl;
    }
    std::string mine;  // empty: a deletion
    std::set<std::string> names;
    if (rf <= rl && in_student_names(*b.r, rf, rl, b.a, b.s, mine)) {
      names = b.r->names_in(rf, rl);
    } else if (rf <= rl) {
      // The reference reads a local the student does not have (a one-line output has no
      // `result`): its whole right-hand side with that local written out, against the student's.
      std::string whole;
      if (!in_student_names_inlined(*b.r, rs->rhs_first, rs->rhs_last, b.a, b.s, whole, names) ||
          !differing_part(b, ss, whole, sf, sl, mine, names))
        continue;
    }
    const auto theirs = b.s.names_in(sf, sl);
    std::vector<std::string> added, removed;
    for (const std::string& n : names)
      if (!theirs.count(n)) added.push_back(n);
    for (const std::string& n : theirs)
      if (!names.count(b.reference_name(n))) removed.push_back(n);
    // A mix() taken out is how the colour was put together (names_in leaves calls out).
    for (size_t k = sf; k + 1 <= sl; ++k)
      if (b.s.is(k, "mix") && b.s.is(k + 1, "(") && mine.find("mix(") == std::string::npos) {
        removed.push_back("mix");
        break;
      }
    b.emit_tokens("restore-statement", sf, sl, mine, added, removed);
  }
}

// A loop header written as the reference writes it, paired in order (for loops are not
// statements of the view: their brackets are skipped whole): i < NR_POINT_LIGHTS - 1 -> i <
// NR_POINT_LIGHTS. Only when both have the same number of loops.
void restore_loop_headers(Builder& b) {
  if (!b.r) return;
  auto headers = [](const ShaderView& v) {
    std::vector<std::pair<size_t, size_t>> out;  // the tokens inside the brackets
    for (size_t i = 0; i + 1 < v.tokens().size(); ++i)
      if (v.is(i, "for") && v.is(i + 1, "(")) {
        const size_t c = v.close_of(i + 1);
        if (c < v.tokens().size() && c > i + 2) out.push_back({i + 2, c - 1});
      }
    return out;
  };
  const auto mine = headers(b.s), theirs = headers(*b.r);
  if (mine.size() != theirs.size()) return;
  const auto& t = b.s.tokens();
  const auto& rt = b.r->tokens();
  for (size_t n = 0; n < mine.size(); ++n) {
    size_t sf = mine[n].first, sl = mine[n].second, rf = theirs[n].first, rl = theirs[n].second;
    auto same = [&](size_t i, size_t j) { return b.reference_name(t[i].text) == rt[j].text; };
    while (sf <= sl && rf <= rl && same(sf, rf)) ++sf, ++rf;
    while (sl >= sf && rl >= rf && same(sl, rl)) --sl, --rl;
    if (sf > sl) continue;  // equal, or an insertion: not made here
    std::string text;  // empty: a deletion
    if (rf <= rl && !in_student_names(*b.r, rf, rl, b.a, b.s, text)) continue;
    b.emit_tokens("restore-loop", sf, sl, text, {}, {});
  }
}

// A constant the reference does not have, made one the reference has and the student lacks.
void restore_constants(Builder& b) {
  if (!b.r) return;
  auto values = [](const ShaderView& v) {
    std::vector<std::pair<double, std::string>> out;
    for (const Token& t : v.tokens())
      if (t.kind == Token::number) out.push_back({std::strtod(t.text.c_str(), nullptr), t.text});
    return out;
  };
  const auto mine = values(b.s), ref = values(*b.r);
  auto has = [](const std::vector<std::pair<double, std::string>>& in, double x) {
    for (const auto& [v, text] : in)
      if (v == x) return true;
    return false;
  };
  const auto& t = b.s.tokens();
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i].kind != Token::number || has(ref, std::strtod(t[i].text.c_str(), nullptr))) continue;
    std::set<double> tried;
    for (const auto& [v, text] : ref)
      if (!has(mine, v) && tried.insert(v).second) b.emit_tokens("restore-constant", i, i, text);
  }
  // The same for a constant kept in a macro (`#define SPECULAR_STRENGTH 5.0`).
  for (const DefinedConstant& d : b.defines()) {
    if (has(ref, std::strtod(d.value.c_str(), nullptr))) continue;
    std::set<double> tried;
    for (const auto& [v, text] : ref)
      if (!has(mine, v) && tried.insert(v).second) b.emit("restore-constant", d.begin, d.end, text);
  }
}

// layout (location = N) of an input the reference declares at another location.
void restore_layouts(Builder& b) {
  if (!b.r) return;
  auto locations = [](const ShaderView& v) {
    std::map<std::string, size_t> at;  // input name -> its location's number token
    const auto& t = v.tokens();
    for (size_t i = 0; i + 5 < t.size(); ++i) {
      if (!v.is(i, "layout") || !v.is(i + 1, "(")) continue;
      size_t close = v.close_of(i + 1), num = t.size();
      for (size_t k = i + 2; k < close; ++k)
        if (v.is(k, "location") && v.is(k + 1, "=") && k + 2 < close) num = k + 2;
      for (size_t k = close + 1; k < t.size() && !v.is(k, ";"); ++k)
        if (t[k].kind == Token::ident && v.is(k + 1, ";") && num < t.size()) at[t[k].text] = num;
    }
    return at;
  };
  const auto mine = locations(b.s), ref = locations(*b.r);
  for (const auto& [name, tok] : mine) {
    auto it = ref.find(name);
    if (it != ref.end() && b.r->tokens()[it->second].text != b.s.tokens()[tok].text)
      b.emit_tokens("restore-layout", tok, tok, b.r->tokens()[it->second].text, {name}, {});
  }
}

// A uniform the reference does not declare, renamed everywhere to the one it most
// likely means (`lightcolor` for lightColor, `material.shinines`, `lightPosition` for
// lightPos): the case binds the reference's names, so the misspelt one stays zero.
void restore_names(Builder& b) {
  if (!b.r) return;
  for (const auto& [name, type] : b.s.uniforms()) {
    if (b.r->uniforms().count(name)) continue;
    std::string best;
    size_t dist = 3;
    for (const auto& [rn, rt] : b.r->uniforms()) {
      if (rt != type || b.s.uniforms().count(rn)) continue;
      const size_t d = lower(rn) == lower(name) ? 0 : edit_distance(lower(name), lower(rn));
      if (d < dist) dist = d, best = rn;
    }
    if (best.empty()) {  // a longer or shorter name for the one uniform it can mean: lightPosition for lightPos
      int found = 0;
      for (const auto& [rn, rt] : b.r->uniforms()) {
        const std::string x = lower(name), y = lower(rn);
        const std::string& shorter = x.size() < y.size() ? x : y;
        const std::string& longer = x.size() < y.size() ? y : x;
        if (rt == type && !b.s.uniforms().count(rn) && shorter.size() >= 5 && longer.rfind(shorter, 0) == 0)
          ++found, best = rn;
      }
      if (found != 1) continue;
    }
    // The last part of the path is what differs (the member, or the whole name).
    const size_t dot = name.rfind('.'), rdot = best.rfind('.');
    const std::string from = name.substr(dot == std::string::npos ? 0 : dot + 1);
    const std::string to = best.substr(rdot == std::string::npos ? 0 : rdot + 1);
    if (name.substr(0, dot == std::string::npos ? 0 : dot) != best.substr(0, rdot == std::string::npos ? 0 : rdot))
      continue;
    std::string text;
    size_t at = 0, shown = std::string::npos;
    for (const Token& t : b.s.tokens()) {
      if (t.kind != Token::ident || t.text != from) continue;
      text += b.s.text().substr(at, t.begin - at) + to;
      at = t.end;
      if (shown == std::string::npos) shown = t.begin;
    }
    text += b.s.text().substr(at);
    if (shown != std::string::npos)
      b.emit_text("rename", shown, shown + from.size(), to, text, {best}, {name});
  }
}

// An output the reference writes and the student never assigns (FragPos = ...).
void insert_statements(Builder& b) {
  if (!b.r) return;
  const auto& rst = b.r->statements();
  for (size_t j = 0; j < rst.size(); ++j) {
    const Statement& rs = rst[j];
    if (rs.lhs.empty() || !rs.type.empty() || b.s.statements().empty()) continue;
    // An output the student never writes, or an accumulation with no statement of the
    // student's doing its job (result += CalcSpotLight(...), diffuse *= attenuation).
    const bool accumulates = rs.op == "+=" || rs.op == "-=" || rs.op == "*=" || rs.op == "/=";
    if (accumulates) {
      // Present when a statement of the student's adds the same thing to the same variable.
      std::string rhs;
      if (!in_student_names(*b.r, rs.rhs_first, rs.rhs_last, b.a, b.s, rhs)) continue;
      auto squeezed = [](std::string x) {
        x.erase(std::remove_if(x.begin(), x.end(), [](unsigned char c) { return std::isspace(c); }), x.end());
        return x;
      };
      const auto to = b.a.to_student.find(rs.lhs);
      const std::string lhs = to != b.a.to_student.end() ? to->second : rs.lhs;
      bool present = false;
      for (const Statement& ss : b.s.statements())
        present = present || (ss.lhs == lhs && ss.op == rs.op && ss.has_rhs() &&
                              squeezed(b.s.source(ss.rhs_first, ss.rhs_last)) == squeezed(rhs));
      if (present) continue;
    } else {
      if (!b.s.outputs().count(rs.lhs)) continue;
      bool written = false;
      for (const Statement& ss : b.s.statements()) written = written || ss.lhs == rs.lhs;
      if (written) continue;
    }
    std::string mine;
    if (!in_student_names(*b.r, rs.first, rs.last, b.a, b.s, mine)) continue;
    // Before the student's statement that does the next reference statement's job, else at the end.
    size_t before = b.s.statements().back().last + 1;
    for (size_t n = j + 1; n < rst.size(); ++n)
      if (b.a.student_statement[n] >= 0) {
        before = b.s.statements()[static_cast<size_t>(b.a.student_statement[n])].first;
        break;
      }
    if (before >= b.s.tokens().size()) continue;
    const size_t at = b.s.tokens()[before].begin;
    // The assigned name first, then (for an accumulation) the names it adds or scales by.
    std::vector<std::string> added{rs.lhs};
    if (accumulates)
      for (const std::string& n : b.r->names_in(rs.rhs_first, rs.rhs_last)) added.push_back(n);
    b.emit("insert-statement", at, at, mine + "\n    ", added, {});
  }
}

// A call written as the reference writes it (reflect(-lightDir, norm), vec4(aPos, 1.0)).
void restore_calls(Builder& b) {
  if (!b.r) return;
  const auto& t = b.s.tokens();
  const auto& rt = b.r->tokens();
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i].kind != Token::ident || !b.s.is(i + 1, "(") || (i > 0 && b.s.is(i - 1, "."))) continue;
    const size_t close = b.s.close_of(i + 1);
    if (close >= t.size()) continue;
    const auto theirs = b.s.names_in(i + 2, close - 1);
    for (size_t j = 0; j + 1 < rt.size(); ++j) {
      if (rt[j].text != t[i].text || !b.r->is(j + 1, "(")) continue;
      const size_t rclose = b.r->close_of(j + 1);
      std::string mine;
      if (rclose >= rt.size() || !in_student_names(*b.r, j, rclose, b.a, b.s, mine)) continue;
      const auto names = b.r->names_in(j + 2, rclose - 1);
      bool shared = false;
      for (const std::string& n : theirs) shared = shared || names.count(b.reference_name(n));
      if (!shared) continue;
      std::vector<std::string> added, removed;
      for (const std::string& n : names)
        if (!theirs.count(n)) added.push_back(n);
      b.emit_tokens("restore-call", i, close, mine, added, removed);
    }
  }
}

}  // namespace repair

using repair::distance;
using repair::names_distance;
using repair::token_counts;

std::vector<Repair> make_repairs(const ShaderView& student, const ShaderView* reference, size_t limit) {
  // Generated whole (up to a bound against hostile input), then ordered, then cut.
  constexpr size_t kGenerated = 4000;
  repair::Builder b(student, reference, kGenerated);
  using namespace repair;
  for (auto op : {remove_swizzles, swap_pow_arguments, restore_statements, restore_loop_headers, restore_constants, restore_layouts, restore_names,
                  inverse_mutants, add_calls, add_terms, use_unused_locals, add_factors, regroup, operators,
                  matrix_orders, insert_statements, restore_calls, uniform_for_constant, unmix, removals})
    op(b);
  std::vector<Repair> out = with_copies(student, b.take());
  std::map<std::string, int> ref;
  int before = 0, names_before = 0;
  if (reference) {
    ref = token_counts(reference->text(), {});
    const auto mine = token_counts(student.text(), b.a.to_reference);
    before = distance(mine, ref);
    names_before = names_distance(mine, ref);
  }
  for (size_t i = 0; i < out.size(); ++i) {
    Repair& r = out[i];
    r.size = static_cast<int>(tokenize(student.text().substr(r.begin, r.end - r.begin)).size() +
                              tokenize(r.replacement).size());
    if (!reference) continue;
    const auto edited = token_counts(r.text, b.a.to_reference);
    r.closer = distance(edited, ref) - before;
    // An edit made in every copy of a statement (right after the same edit of the first copy,
    // with_copies) ties with that one: the copy alone is still tried first.
    r.names_closer = !r.copies.empty() && i > 0 ? out[i - 1].names_closer : names_distance(edited, ref) - names_before;
  }
  std::stable_sort(out.begin(), out.end(), likelier);
  if (out.size() > limit) out.resize(limit);
  return out;
}

bool combine_repairs(const std::string& original, const Repair& a, const Repair& b, std::string& text) {
  if (!a.one_range || !b.one_range) return false;
  const Repair& first = a.begin <= b.begin ? a : b;
  const Repair& second = a.begin <= b.begin ? b : a;
  if (first.end > second.begin || (first.begin == second.begin && first.end == second.end)) return false;
  text = original.substr(0, first.begin) + first.replacement + original.substr(first.end, second.begin - first.end) +
         second.replacement + original.substr(second.end);
  return true;
}

}  // namespace sc
