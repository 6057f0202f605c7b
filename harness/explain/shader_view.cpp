#include "explain/shader_view.h"

#include <algorithm>
#include <cctype>

#include "core/glsl_type.h"

namespace sc {
namespace {

bool is_type_name(const std::string& s) {
  glsl::Type t;
  return glsl::builtin_type(s, t);
}

bool is_keyword(const std::string& s) {
  static const std::set<std::string> words = {"if", "else", "for", "while", "do", "return", "break", "continue",
                                              "discard", "const", "in", "out", "inout", "uniform", "layout",
                                              "struct", "true", "false", "highp", "mediump", "lowp", "precision",
                                              "flat", "smooth", "noperspective", "centroid", "location"};
  return words.count(s) > 0;
}

// The multiset of a range's token texts, with the student's local names written as the reference's.
std::vector<std::string> token_bag(const ShaderView& v, size_t first, size_t last,
                                   const std::map<std::string, std::string>* rename) {
  std::vector<std::string> bag;
  for (size_t k = first; k <= last && k < v.tokens().size(); ++k) {
    std::string s = v.tokens()[k].text;
    if (rename) {
      auto it = rename->find(s);
      if (it != rename->end() && !(k > 0 && v.is(k - 1, "."))) s = it->second;
    }
    bag.push_back(std::move(s));
  }
  std::sort(bag.begin(), bag.end());
  return bag;
}

double jaccard(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a.empty() && b.empty()) return 1;
  std::vector<std::string> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  const double uni = static_cast<double>(a.size() + b.size() - common.size());
  return uni > 0 ? static_cast<double>(common.size()) / uni : 0;
}

}  // namespace

ShaderView::ShaderView(std::string text) : text_(std::move(text)), t_(tokenize(text_)) {
  line_starts_.push_back(0);
  for (size_t k = 0; k < text_.size(); ++k)
    if (text_[k] == '\n') line_starts_.push_back(k + 1);
  collect();
}

std::string ShaderView::source(size_t first, size_t last) const {
  if (first > last || last >= t_.size()) return "";
  return text_.substr(t_[first].begin, t_[last].end - t_[first].begin);
}

int ShaderView::line_of(size_t offset) const {
  return static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - line_starts_.begin());
}

int ShaderView::column_of(size_t offset) const {
  return static_cast<int>(offset - line_starts_[static_cast<size_t>(line_of(offset) - 1)]) + 1;
}

size_t ShaderView::close_of(size_t open) const { return closing_bracket(t_, open); }

size_t ShaderView::open_of(size_t close) const { return opening_bracket(t_, close); }

size_t ShaderView::declaration_of(const std::string& name) const {
  auto it = declarations_.find(name);
  return it == declarations_.end() ? t_.size() : it->second;
}

bool ShaderView::declared(const std::string& name) const {
  return uniforms_.count(name) || locals_.count(name) || inputs_.count(name) || outputs_.count(name);
}

bool ShaderView::name_at(size_t i, std::string& name, size_t& last) const {
  if (i >= t_.size() || t_[i].kind != Token::ident || (i > 0 && is(i - 1, "."))) return false;
  if (is(i + 1, ".") && i + 2 < t_.size() && uniforms_.count(t_[i].text + "." + t_[i + 2].text)) {
    name = t_[i].text + "." + t_[i + 2].text, last = i + 2;
    return true;
  }
  name = t_[i].text, last = i;
  return true;
}

std::set<std::string> ShaderView::names_in(size_t first, size_t last) const {
  std::set<std::string> out;
  for (size_t k = first; k <= last && k < t_.size(); ++k) {
    std::string n;
    size_t end;
    if (!name_at(k, n, end)) continue;
    if (is_type_name(n) || is_keyword(n) || is(end + 1, "(")) continue;
    out.insert(n);
    if (n.find('.') != std::string::npos) out.insert(t_[k].text);
    k = end;
  }
  return out;
}

void ShaderView::collect() {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> structs;  // S -> (type, member)
  for (size_t i = 0; i + 2 < t_.size(); ++i)
    if (is(i, "struct") && t_[i + 1].kind == Token::ident && is(i + 2, "{")) {
      size_t close = close_of(i + 2);
      for (size_t k = i + 3; k + 2 <= close && k + 2 < t_.size(); ++k)
        if (t_[k].kind == Token::ident && t_[k + 1].kind == Token::ident && (is(k + 2, ";") || is(k + 2, "[")))
          structs[t_[i + 1].text].push_back({t_[k].text, t_[k + 1].text}), k += 2;
    }
  auto known_type = [&](const std::string& s) { return is_type_name(s) || structs.count(s); };

  std::set<size_t> declaring;  // tokens that declare a name
  int depth = 0;
  size_t start = 0;
  for (size_t i = 0; i < t_.size(); ++i) {
    const std::string& x = t_[i].text;
    if (x == "{" && i >= 2 && is(i - 2, "struct")) {  // a struct's members are not statements, nor uses
      const size_t c = close_of(i);
      for (size_t k = i; k < c && k < t_.size(); ++k) declaring.insert(k);
      i = c < t_.size() ? c : t_.size() - 1;
      start = i + 1;
      continue;
    }
    if (x == "{") {
      ++depth, start = i + 1;
      continue;
    }
    if (x == "}") {
      --depth, start = i + 1;
      continue;
    }
    if (x == "(") {  // a statement's own brackets (calls, the `;` of `for (;;)`) are skipped whole
      size_t c = close_of(i);
      if (c < t_.size()) {
        i = c;
        continue;
      }
    }
    if (x != ";") continue;
    size_t first = start, last = i;
    start = i + 1;
    if (first >= last) continue;
    if (depth == 0) {
      // uniform T a, b;  in T x;  out T y;  layout (...) in T z;
      size_t k = first;
      if (is(k, "layout") && is(k + 1, "(")) k = close_of(k + 1) + 1;
      while (k < last && (is(k, "flat") || is(k, "smooth") || is(k, "noperspective") || is(k, "centroid"))) ++k;
      std::string storage = k < last ? t_[k].text : "";
      if (storage == "attribute") storage = "in";
      if (storage == "varying") storage = "in";  // either way: a name the stage reads
      if (storage != "uniform" && storage != "in" && storage != "out") continue;
      ++k;
      while (k < last && (is(k, "highp") || is(k, "mediump") || is(k, "lowp"))) ++k;
      if (k >= last) continue;
      const std::string type = t_[k].text;
      for (size_t n = k + 1; n < last; ++n) {
        if (t_[n].kind != Token::ident || !(is(n + 1, ",") || is(n + 1, ";") || is(n + 1, "["))) continue;
        const std::string& name = t_[n].text;
        declaring.insert(n);
        declarations_[name] = n;
        auto& into = storage == "uniform" ? uniforms_ : storage == "in" ? inputs_ : outputs_;
        into[name] = type;
        auto s = structs.find(type);
        if (storage == "uniform" && s != structs.end())
          for (const auto& [mtype, member] : s->second) uniforms_[name + "." + member] = mtype;
      }
      continue;
    }
    // Inside a function: skip `if (...)` / `else` in front of a simple statement.
    size_t k = first;
    while (k < last && (is(k, "if") || is(k, "else") || is(k, "while") || is(k, "for"))) {
      if (is(k + 1, "(")) k = close_of(k + 1) + 1;
      else ++k;
    }
    if (k >= last || is(k, "return")) continue;
    Statement s;
    s.first = k, s.last = last;
    if (is(k, "const")) ++k;
    if (k + 1 < last && known_type(t_[k].text) && t_[k + 1].kind == Token::ident) {
      s.type = t_[k].text;
      s.lhs = t_[k + 1].text;
      locals_[s.lhs] = s.type;
      declarations_[s.lhs] = k + 1;
      declaring.insert(k + 1);
      if (is(k + 2, "=")) s.op = "=", s.rhs_first = k + 3, s.rhs_last = last - 1;
    } else if (t_[k].kind == Token::ident) {
      size_t j = k;
      s.lhs = t_[k].text;
      while (j + 2 < last && is(j + 1, ".") && t_[j + 2].kind == Token::ident) j += 2;  // result.rgb = ...
      if (j + 1 < last && is(j + 1, "[")) j = close_of(j + 1);
      static const std::set<std::string> ops = {"=", "+=", "-=", "*=", "/="};
      if (j + 1 < last && ops.count(t_[j + 1].text)) s.op = t_[j + 1].text, s.rhs_first = j + 2, s.rhs_last = last - 1;
      else s.lhs.clear();
    }
    statements_.push_back(s);
  }
  // A function's parameters are locals of it (the chapters' light functions read `light.direction`
  // and `normal`), and so is a for loop's counter (`pointLights[i]`): without them no edit could
  // bring back the reference's code there.
  for (size_t i = 0; i + 3 < t_.size(); ++i)
    if (is(i, "for") && is(i + 1, "(") && known_type(t_[i + 2].text) && t_[i + 3].kind == Token::ident) {
      locals_.emplace(t_[i + 3].text, t_[i + 2].text);
      declarations_.emplace(t_[i + 3].text, i + 3);
      declaring.insert(i + 3);
    }
  for (size_t i = 1; i + 1 < t_.size(); ++i) {
    if (t_[i].kind != Token::ident || !is(i + 1, "(") || !(known_type(t_[i - 1].text) || is(i - 1, "void"))) continue;
    const size_t close = close_of(i + 1);
    if (close >= t_.size() || !is(close + 1, "{")) continue;  // a definition, not a prototype
    for (size_t k = i + 2; k + 1 < close; ++k)
      if (known_type(t_[k].text) && t_[k + 1].kind == Token::ident &&
          (k + 2 == close || is(k + 2, ",") || is(k + 2, "["))) {
        locals_.emplace(t_[k + 1].text, t_[k].text);
        declarations_.emplace(t_[k + 1].text, k + 1);
        declaring.insert(k + 1);
      }
  }
  for (size_t i = 0; i < t_.size(); ++i) {
    if (declaring.count(i)) continue;
    std::string n;
    size_t end;
    if (!name_at(i, n, end)) continue;
    used_.insert(n);
    if (n.find('.') != std::string::npos) used_.insert(t_[i].text);
    i = end;
  }
}

Alignment align(const ShaderView& s, const ShaderView& r) {
  Alignment a;
  // Locals of the same name are the same variable; outputs too (FragColor is FragColor).
  for (const auto& [name, type] : s.locals())
    if (r.locals().count(name)) a.to_reference[name] = name;
  if (s.outputs().size() == 1 && r.outputs().size() == 1 && s.outputs().begin()->second == r.outputs().begin()->second)
    a.to_reference[s.outputs().begin()->first] = r.outputs().begin()->first;
  // The rest by what they hold: the reference's local of the same type whose
  // initialiser is most alike (after the names already paired), twice so a pair
  // found late helps the earlier ones.
  for (int pass = 0; pass < 2; ++pass) {
    std::set<std::string> taken;
    for (const auto& [sn, rn] : a.to_reference) taken.insert(rn);
    for (const Statement& ss : s.statements()) {
      if (ss.type.empty() || a.to_reference.count(ss.lhs) || !ss.has_rhs()) continue;
      const auto bag = token_bag(s, ss.rhs_first, ss.rhs_last, &a.to_reference);
      double best = 0.5;
      std::string pick;
      for (const Statement& rs : r.statements()) {
        if (rs.type != ss.type || taken.count(rs.lhs) || s.locals().count(rs.lhs) || !rs.has_rhs()) continue;
        double j = jaccard(bag, token_bag(r, rs.rhs_first, rs.rhs_last, nullptr));
        if (j > best) best = j, pick = rs.lhs;
      }
      if (!pick.empty()) a.to_reference[ss.lhs] = pick, taken.insert(pick);
    }
  }
  for (const auto& [sn, rn] : a.to_reference) a.to_student[rn] = sn;

  // Statements: the student's that assigns the same variable, in the same way (a
  // declaration to a declaration, `+=` to `+=`: `vec3 result = vec3(0.0)` is what the
  // reference's `vec3 result = CalcDirLight(...)` became, not `result += CalcSpotLight(...)`);
  // else the most alike.
  for (const Statement& rs : r.statements()) {
    const auto rbag = token_bag(r, rs.first, rs.last, nullptr);
    auto it = a.to_student.find(rs.lhs);
    const std::string want = it != a.to_student.end() ? it->second : rs.lhs;
    int pick = -1;
    double best = -1;
    for (size_t k = 0; k < s.statements().size(); ++k) {
      const Statement& ss = s.statements()[k];
      const double j = jaccard(token_bag(s, ss.first, ss.last, &a.to_reference), rbag);
      const bool same = !rs.lhs.empty() && ss.lhs == want;
      const bool same_kind = same && ss.op == rs.op && ss.type.empty() == rs.type.empty();
      const double score = (same ? 2.0 : 0.0) + (same_kind ? 1.0 : 0.0) + j;
      if ((same || j >= 0.4) && score > best) best = score, pick = static_cast<int>(k);
    }
    a.student_statement.push_back(pick);
  }
  return a;
}

bool in_student_names(const ShaderView& ref, size_t first, size_t last, const Alignment& a, const ShaderView& student,
                      std::string& out) {
  out.clear();
  const auto& t = ref.tokens();
  if (first > last || last >= t.size()) return false;
  size_t at = t[first].begin;
  for (size_t k = first; k <= last; ++k) {
    out += ref.text().substr(at, t[k].begin - at);
    at = t[k].end;
    std::string word = t[k].text;
    const bool member = k > 0 && ref.is(k - 1, ".");
    if (t[k].kind == Token::ident && !member && !ref.is(k + 1, "(") && !is_type_name(word) && !is_keyword(word) &&
        word.rfind("gl_", 0) != 0) {
      auto it = a.to_student.find(word);
      if (it != a.to_student.end()) word = it->second;
      else if (ref.locals().count(word) && !student.locals().count(word)) return false;
      if (!student.declared(word)) return false;
    }
    out += word;
  }
  return true;
}

bool in_student_names_inlined(const ShaderView& ref, size_t first, size_t last, const Alignment& a,
                              const ShaderView& student, std::string& out, std::set<std::string>& names, int depth) {
  out.clear();
  names.clear();
  const auto& t = ref.tokens();
  if (first > last || last >= t.size()) return false;
  auto gap = [&](size_t k) { return k > first ? ref.text().substr(t[k - 1].end, t[k].begin - t[k - 1].end) : ""; };
  size_t run = first;  // the first token of the run kept as it is
  auto flush = [&](size_t end) {  // the run [run, end)
    if (run >= end) return true;
    std::string part;
    if (!in_student_names(ref, run, end - 1, a, student, part)) return false;
    out += gap(run) + part;
    const auto n = ref.names_in(run, end - 1);
    names.insert(n.begin(), n.end());
    return true;
  };
  for (size_t k = first; k <= last; ++k) {
    const std::string& w = t[k].text;
    if (t[k].kind != Token::ident || (k > 0 && ref.is(k - 1, ".")) || ref.is(k + 1, "(") || !ref.locals().count(w) ||
        a.to_student.count(w) || student.declared(w))
      continue;
    const Statement* def = nullptr;
    int assigned = 0;
    for (const Statement& s : ref.statements())
      if (s.lhs == w) {
        ++assigned;
        if (!s.type.empty() && s.has_rhs()) def = &s;
      }
    std::string inner;
    std::set<std::string> inner_names;
    if (!def || assigned != 1 || depth <= 0 || !flush(k) ||
        !in_student_names_inlined(ref, def->rhs_first, def->rhs_last, a, student, inner, inner_names, depth - 1))
      return false;
    // Bare where it stands alone (the whole text, an argument, a right-hand side), else in brackets.
    auto alone = [&](size_t j, const char* a1, const char* a2, const char* a3) {
      return j < t.size() && (ref.is(j, a1) || ref.is(j, a2) || ref.is(j, a3));
    };
    const bool bare = first == last || def->rhs_first == def->rhs_last ||
                      (k > 0 && alone(k - 1, "(", ",", "=") && alone(k + 1, ")", ",", ";"));
    out += gap(k) + (bare ? inner : "(" + inner + ")");
    names.insert(inner_names.begin(), inner_names.end());
    run = k + 1;
  }
  return flush(last + 1);
}

}  // namespace sc
