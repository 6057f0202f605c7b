#include "explain/cause_names.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "accuracy/mutator_tokens.h"
#include "explain/chapter_names.h"
#include "explain/term_of_name.h"

namespace sc {

using naming::has;
using naming::light_calls;
using naming::lower;
using naming::term_of_name;

namespace {

// The variable a source line assigns: "vec3 ambient = ..." -> "ambient", "FragColor = ..." -> "FragColor".
std::string assigned(const std::string& line) {
  size_t eq = line.find('=');
  if (eq == std::string::npos || (eq + 1 < line.size() && line[eq + 1] == '=')) return "";
  std::string lhs = line.substr(0, eq);
  while (!lhs.empty() && !std::isalnum(static_cast<unsigned char>(lhs.back())) && lhs.back() != '_') lhs.pop_back();
  size_t b = lhs.size();
  while (b > 0 && (std::isalnum(static_cast<unsigned char>(lhs[b - 1])) || lhs[b - 1] == '_')) --b;
  return lhs.substr(b);
}

bool is_colour(const std::string& term) { return term == "light-colour" || term == "object-colour"; }

// The lighting term an accumulation the edit sits in adds (`color += 0.5 * spec * lightColor;`
// adds the specular term), by the names left in it after the edit; "" when the statement is no
// `+=` or names no term.
// The first token of the statement the edit sits in, in the edited text `t`.
size_t statement_start(const std::vector<Token>& t, const Repair& r) {
  size_t k = 0;
  while (k < t.size() && t[k].end <= r.begin) ++k;
  while (k > 0 && t[k - 1].text != ";" && t[k - 1].text != "{" && t[k - 1].text != "}") --k;
  return k;
}

// The one term the names of the edited statement (after the edit) belong to, the variable it
// assigns aside: `vec3 pos = normalize(FragPos)` is position, `vec3 colore = normalize(objectColor)`
// object-colour; "" when they belong to none or to several (`color = lightColor * objectColor`).
std::string statement_term(const Repair& r) {
  const std::vector<Token> t = tokenize(r.text);
  std::set<std::string> terms;
  for (size_t j = statement_start(t, r); j < t.size() && t[j].text != ";" && t[j].text != "{"; ++j) {
    const bool assigned_here = j + 1 < t.size() && (t[j + 1].text == "=" || t[j + 1].text == "+=");
    if (t[j].kind != Token::ident || assigned_here) continue;
    const std::string term = term_of_name(t[j].text);
    if (!term.empty()) terms.insert(term);
  }
  return terms.size() == 1 ? *terms.begin() : "";
}

std::string accumulated_term(const Repair& r) {
  const std::vector<Token> t = tokenize(r.text);
  const size_t first = statement_start(t, r);
  if (first + 1 >= t.size() || t[first + 1].text != "+=") return "";
  for (size_t j = first + 2; j < t.size() && t[j].text != ";"; ++j) {
    if (t[j].kind != Token::ident) continue;
    const std::string term = term_of_name(t[j].text);
    if (term == "ambient" || term == "diffuse" || term == "specular") return term;
  }
  return "";
}

// Whether the name a repair puts in is multiplied by itself there (`lightColor * lightColor`).
bool beside_itself(const Repair& r) {
  const std::vector<Token> t = tokenize(r.text);
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k].begin != r.begin || t[k].text != r.replacement) continue;
    return (k >= 2 && t[k - 1].text == "*" && t[k - 2].text == r.replacement) ||
           (k + 2 < t.size() && t[k + 1].text == "*" && t[k + 2].text == r.replacement);
  }
  return false;
}

}  // namespace

std::string code_quote(const std::string& s) {
  std::string o;
  for (char c : s) {
    const char x = (c == '\n' || c == '\t' || c == '\r') ? ' ' : c;
    if (x == ' ' && !o.empty() && o.back() == ' ') continue;  // a line break and its indent read as one space
    o += x;
  }
  return "`" + o + "`";
}

std::string removed_part(const std::string& before, const std::string& after) {
  const std::vector<Token> b = tokenize(before), a = tokenize(after);
  size_t p = 0, q = 0;
  while (p < b.size() && p < a.size() && b[p].text == a[p].text) ++p;
  while (q < b.size() - p && q < a.size() - p && b[b.size() - 1 - q].text == a[a.size() - 1 - q].text) ++q;
  if (p + q >= b.size()) return "";
  size_t first = p, last = b.size() - 1 - q;
  // The operator that joined the removed part is not part of it.
  while (first < last && (b[first].text == "*" || b[first].text == "+")) ++first;
  while (last > first && (b[last].text == "*" || b[last].text == "+")) --last;
  return before.substr(b[first].begin, b[last].end - b[first].begin);
}

const std::vector<std::string>& cause_terms() {
  static const std::vector<std::string> t = {"ambient", "diffuse", "specular", "shininess", "light-colour",
                                             "object-colour", "light-direction", "view-direction", "reflection",
                                             "normal", "position", "output",
                                             // Lighting maps, Light casters, Multiple lights
                                             "texture-coordinates", "diffuse-map", "specular-map", "attenuation",
                                             "spotlight-cutoff", "spotlight-edge", "lights"};
  return t;
}

CauseName name_cause(const Mutant& m, bool quote_line) {
  const std::string lhs = assigned(m.context);
  const std::string where = quote_line ? " (in " + code_quote(m.context) + ")" : "";
  CauseName c;
  c.term = term_of_name(lhs);
  if (c.term == "output") c.term.clear();  // decided last, once the edit is known

  if (name_chapter_cause(m, lhs, where, c)) {
    // the chapters' mistakes (above)
  } else if (m.op == "drop-term") {
    const std::string missing = removed_part(m.before, m.after);
    std::string t = term_of_name(missing);
    for (const char* w : {"ambient", "diffuse", "specular"})
      if (has(missing, w)) t = w;
    if (!t.empty()) c.term = t;
    c.phrase = "the " + (t.empty() ? std::string("term ") + code_quote(missing) : c.term + " term") +
               " is left out of " + code_quote(m.before);
  } else if (m.op == "drop-factor") {
    const std::string name = removed_part(m.before, m.after);
    const std::string t = term_of_name(name);
    if (has(m.before, "anormal") && has(name, "inverse")) {
      c.term = "normal";
      c.phrase = "the normals are not transformed by the normal matrix (" + code_quote(m.after) + " instead of " +
                 code_quote(m.before) + ")";
    } else if (name == "model") {
      c.term = "position";
      c.phrase = "the position is not transformed by the model matrix (" + code_quote(m.after) + " instead of " +
                 code_quote(m.before) + ")";
    } else {
      if (t == "light-colour" || t == "object-colour") c.term = t;
      else if (c.term.empty()) c.term = t;
      c.phrase = code_quote(name) + " is left out of " + code_quote(m.before) + where;
    }
  } else if (m.op == "const-vector") {
    std::string t = term_of_name(m.before);
    c.term = t.empty() ? c.term : t;
    c.phrase = code_quote(m.before) + " is not used: the render looks as if it were white, vec3(1.0)" + where;
  } else if (m.op == "swap-uniform") {
    const std::string belongs = term_of_name(m.before), used = term_of_name(m.after);
    std::string t = used == belongs ? c.term : belongs;
    // One colour for the other (objectColor where lightColor belongs in the specular term):
    // the colour that belongs, whatever term the statement computes.
    const bool colours = is_colour(belongs) && is_colour(used);
    if (c.term.empty() || lhs == "result" || lhs == "FragColor" || colours) c.term = t.empty() ? c.term : t;
    c.phrase = code_quote(m.after) + " is used where " + code_quote(m.before) + " belongs" + where;
  } else if (m.op == "exponent" || (m.op == "scale-literal" && has(m.context, "pow("))) {
    bool exponent = m.op == "exponent" || m.context.find(m.before) > m.context.find(',');
    c.term = exponent ? "shininess" : c.term;
    c.phrase = exponent ? "the shininess (the exponent of pow) is wrong: " + code_quote(m.before) + " acts like " +
                              code_quote(m.after)
                        : "the constant " + code_quote(m.before) + " is wrong" + where;
  } else if (m.op == "scale-literal") {
    if (has(m.context, "vec4(apos")) c.term = "position";
    if (lhs == "FragColor") c.term = "output";
    c.phrase = "the constant " + code_quote(m.before) + " is wrong" + where;
  } else if (m.op == "drop-call") {
    const std::string f = m.before.substr(0, m.before.find('('));
    if (f == "normalize" && has(m.after, "normal")) c.term = "normal";
    if (f == "transpose" || f == "inverse") c.term = "normal";
    c.phrase = code_quote(f + "()") + " is missing around " + code_quote(m.after) + where;
  } else if (m.op == "negate-arg" || m.op == "swap-args") {
    c.term = "reflection";
    c.phrase = "the reflection vector is wrong: " + code_quote(m.after) + " instead of " + code_quote(m.before) +
               " (reflect() wants the incoming direction, -lightDir, and the normal)";
  } else if (m.op == "swap-sub") {
    c.phrase = code_quote(m.before) + " is reversed (" + code_quote(m.after) + ")" + where;
  } else if (m.op == "swap-direction") {
    c.phrase = code_quote(m.after) + " is used where " + code_quote(m.before) + " belongs" + where;
  } else if (m.op == "view-space") {
    c.term = "position";
    c.phrase = "the position is in view space instead of world space (" + code_quote(m.after) +
               "): lighting needs model * position only";
  } else if (m.op == "clamp-sum") {
    c.phrase = "the sum is clamped to 1 before it is multiplied (" + code_quote(m.after) + ")" + where;
  } else {
    c.phrase = code_quote(m.before) + " differs (like " + code_quote(m.after) + ")" + where;
  }
  if (c.term.empty()) c.term = lhs == "FragColor" || lhs == "result" ? "output" : "position";
  return c;
}

namespace {

// The lighting terms of the names an edit puts back, in the order its text has them;
// in the fragment stage FragPos is part of a direction, not a term of its own.
std::vector<std::string> restored_terms(const Repair& r, bool vertex) {
  std::vector<std::string> out;
  for (const Token& t : tokenize(r.replacement)) {
    if (t.kind != Token::ident || std::find(r.added.begin(), r.added.end(), t.text) == r.added.end()) continue;
    const std::string term = term_of_name(t.text);
    if (!term.empty() && (vertex || term != "position") && std::find(out.begin(), out.end(), term) == out.end())
      out.push_back(term);
  }
  return out;
}

// The locals the student declared that the edit leaves unused: names it takes out that the
// edited text has once only, where they are declared (`vec3 ambientDiffuse = ...`), and that
// held something other than what the edit puts in their place.
std::vector<std::string> bypassed_locals(const Repair& r) {
  const std::vector<Token> t = tokenize(r.text);
  std::string put;  // what the edit puts in, without spaces
  for (const Token& p : tokenize(r.replacement)) put += p.text;
  std::vector<std::pair<size_t, std::string>> found;  // where declared, in the order the text has them
  for (const std::string& n : r.removed) {
    int uses = 0;
    size_t at = 0;
    bool declared = false;
    for (size_t k = 0; k < t.size(); ++k) {
      if (t[k].kind != Token::ident || t[k].text != n || (k > 0 && t[k - 1].text == ".")) continue;  // not `.r`
      ++uses, at = k;
      declared = k > 0 && (t[k - 1].text == "vec3" || t[k - 1].text == "vec4" || t[k - 1].text == "float");
    }
    if (uses != 1 || !declared) continue;
    // A local that holds just what the edit puts in its place is right; how it is used is not
    // (`vec4(1.0, colour)`, alpha first).
    std::string held;
    for (size_t k = at + 2; k < t.size() && t[k].text != ";"; ++k) held += t[k].text;
    if (at + 1 < t.size() && t[at + 1].text == "=" && !held.empty() && put.find(held) != std::string::npos) continue;
    found.push_back({at, n});
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

// An edit of the final colour that puts back two or more of the sum's terms, or both colours
// of the product, at once: the way the colour is put together is what is wrong (a constant
// white, a mix(), the lamp's shader), not one of the terms.
bool rebuilds_output(const std::vector<std::string>& restored) {
  int sum = 0, colours = 0;
  for (const std::string& t : restored) {
    sum += t == "ambient" || t == "diffuse" || t == "specular";
    colours += is_colour(t);
  }
  return sum >= 2 || colours >= 2;
}

// The terms a local's definition names by whole names (`lightColor`, not `lightColor.r`).
std::set<std::string> held_terms(const Repair& r, const std::string& local) {
  const std::vector<Token> t = tokenize(r.text);
  std::set<std::string> out;
  for (size_t k = 1; k + 1 < t.size(); ++k) {
    if (t[k].text != local || t[k + 1].text != "=" || t[k - 1].kind != Token::ident) continue;
    for (size_t j = k + 2; j < t.size() && t[j].text != ";"; ++j)
      if (t[j].kind == Token::ident && !(j + 1 < t.size() && t[j + 1].text == ".") && !term_of_name(t[j].text).empty())
        out.insert(term_of_name(t[j].text));
  }
  return out;
}

// The final colour's local of the student's own replaced by the reference's terms, and left
// unused (`ambientDiffuse` -> `(ambientStrength * lightColor) + (diff * lightColor)`): the
// mistake is in what the local holds, one of those terms, not in the way the output is made.
// Those terms: the sum's when it puts back two of them, else the colours; none otherwise, and
// none when a bypassed local names them all.
std::vector<std::string> bypassed_terms(const Repair& r) {
  if ((r.op != "restore-statement" && r.op != "restore-call") || bypassed_locals(r).empty()) return {};
  const std::vector<std::string> restored = restored_terms(r, false);
  if (!rebuilds_output(restored)) return {};
  std::vector<std::string> sum, colours;
  for (const std::string& t : restored) (is_colour(t) ? colours : sum).push_back(t);
  std::vector<std::string>& named = sum.size() >= 2 ? sum : colours;
  // A local that already names every one of them whole holds how they are put together
  // (`result = ambient * diffuse * specular`): that is the output.
  for (const std::string& local : bypassed_locals(r)) {
    const std::set<std::string> held = held_terms(r, local);
    bool all = true;
    for (const std::string& t : named) all = all && held.count(t);
    if (all) return {};
  }
  if (named.size() > 2) named.resize(2);
  return named;
}

}  // namespace

std::vector<std::string> repair_terms(const Repair& r, bool vertex) {
  const std::string one = repair_term(r, vertex);
  // The object's colour multiplied into a term added after the product with it
  // (`result += specular`): how the colour is put together, or the colour missing there.
  if (one == "output" && r.op == "add-factor" && r.reused) return {"output", "object-colour"};
  if (one == "output" && !vertex) {
    std::vector<std::string> bypassed = bypassed_terms(r);
    if (!bypassed.empty()) return bypassed;
  }
  // A vertex shader's statement is about one thing (the position, or the normal).
  if (vertex || one == "output" || (r.op != "restore-statement" && r.op != "restore-call")) return {one};
  // Names of two terms put back by one edit: both mistakes, named together ("a; or b").
  std::vector<std::string> restored = restored_terms(r, vertex);
  if (restored.size() < 2 || !chapter_repair_term(r).empty()) return {one};
  // The vectors of one term's statement put back (`dot(norm, lightDir)` for `cos(angolo)` in
  // `diff = ...`): that term's computation is what is wrong, not two mistakes.
  const std::string own = term_of_name(r.assigns);
  if ((own == "ambient" || own == "diffuse" || own == "specular") &&
      std::find(restored.begin(), restored.end(), own) == restored.end())
    return {one};
  for (const std::string& n : r.removed) {  // a name of a third term taken out is what is wrong (halfwayDir)
    const std::string t = term_of_name(n);
    if (!t.empty() && std::find(restored.begin(), restored.end(), t) == restored.end()) return {one};
  }
  if (restored.size() > 2) restored.resize(2);
  return restored;
}

std::string repair_term(const Repair& r, bool vertex) {
  const std::string fallback = vertex ? "position" : "output";
  std::string of_statement = term_of_name(r.assigns);
  if (vertex && (lower(r.assigns) == "normal")) of_statement = "normal";
  // A local of the student's own that names no term (`pos`, `colore`): the term its statement is about.
  if (of_statement.empty() && !vertex && !r.assigns.empty()) of_statement = statement_term(r);
  if (of_statement.empty()) of_statement = fallback;
  // Whatever the vertex shader's normal statement gets wrong (view * model, the matrices of the
  // position) is about the normal.
  if (vertex && of_statement == "normal") return "normal";
  auto colour = [](const std::vector<std::string>& names) -> std::string {
    for (const std::string& n : names) {
      const std::string t = term_of_name(n);
      if (t == "light-colour" || t == "object-colour") return t;
    }
    return "";
  };
  auto first_term = [](const std::vector<std::string>& names) -> std::string {
    for (const std::string& n : names)
      if (!term_of_name(n).empty()) return term_of_name(n);
    return "";
  };
  const std::string chapter = chapter_repair_term(r);
  if (!chapter.empty()) return chapter;
  if (r.inside == "pow-exponent") return "shininess";
  // pow()'s arguments exchanged, or one pow() too many: the exponent, the shininess, is misused.
  auto has_name = [](const std::vector<std::string>& names, const char* n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  if ((r.op == "swap-arguments" && has_name(r.added, "pow")) || (r.op == "remove-call" && has_name(r.removed, "pow")))
    return "shininess";
  if (r.op == "remove-swizzle") {  // the components of the name reordered
    const std::string t = first_term(r.removed);
    return t.empty() ? of_statement : t;
  }
  if (r.op == "add-call" && r.added.size() > 1 && r.added[0] == "normalize") {
    // The direction that was not unit length, by its name (`normalize(L)` in reflect() is the light's).
    const std::string t = term_of_name(r.added[1]);
    if (!t.empty() && t != "position") return t;
  }
  if (r.op == "restore-loop") return "lights";  // the chapters' one loop is over the point lights
  if (r.inside == "reflect" && !r.added.empty()) {
    // The light's position (or its vector unnormalised, with FragPos) for its direction in
    // reflect(): the light direction.
    int light = 0, other = 0;
    for (const auto* names : {&r.added, &r.removed})
      for (const std::string& n : *names) {
        const std::string t = term_of_name(n);
        light += t == "light-direction", other += !t.empty() && t != "light-direction" && t != "position";
      }
    if (light > 0 && other == 0) return "light-direction";
  }
  if (r.op == "negate" || r.op == "swap-arguments" || r.inside == "reflect") return "reflection";
  if (r.op == "rename") {
    const std::string t = first_term(r.added);
    return t.empty() ? of_statement : t;
  }
  if (r.op == "other-direction") {  // a direction the reference does not have (a halfway vector), else the one that belongs
    std::string t = first_term(r.removed);
    if (t.empty()) t = first_term(r.added);
    return t.empty() ? of_statement : t;
  }
  if (r.op == "add-term" || r.op == "use-local") {
    const std::string t = first_term(r.added);
    return t.empty() ? of_statement : t;
  }
  if (r.op == "add-factor" || r.op == "other-uniform" || r.op == "uniform-for-constant" || r.op == "restore-call" ||
      r.op == "restore-statement" || r.op == "remove-factor" || r.op == "remove-term" || r.op == "remove-statement") {
    if (of_statement != "output" && first_term(r.removed) == "reflection" && first_term(r.added) != "reflection")
      return "reflection";  // a halfway vector taken out where the reflection vector belongs
    // A light's or material's member where another belongs: the term of the one that belongs
    // (`light.ambient` for `light.specular` in a `result += ...` of the student's is specular).
    if (r.op == "other-uniform" && !r.added.empty() && r.added[0].find('.') != std::string::npos) {
      const std::string t = term_of_name(r.added[0]);
      if (t == "ambient" || t == "diffuse" || t == "specular" || t == "shininess") return t;
    }
    // What was wrapped around a colour taken off (`vec3(1.0) - objectColor` -> `objectColor`): that colour.
    if ((r.op == "restore-statement" || r.op == "restore-call") && r.added.empty() &&
        is_colour(term_of_name(r.replacement)))
      return term_of_name(r.replacement);
    // A factor too many in a term the student adds up in one variable (`color += 0.5 * spec *
    // diff * lightColor;`): that term, not the variable's.
    // A factor missing from such a term (`result += light.diffuse * max(dot(n, l), 0.0)` without
    // material.diffuse): that term too; a colour missing is the colour's (below).
    if (r.op == "remove-factor" || (r.op == "add-factor" && colour(r.added).empty())) {
      const std::string accumulated = accumulated_term(r);
      if (!accumulated.empty()) return accumulated;
    }
    // A term added to the colour once too often (`result = result + specular;` after `result +=
    // specular;`): that term.
    if (r.op == "remove-statement")
      for (const std::string& n : r.removed) {
        const std::string t = term_of_name(n);
        if (t == "ambient" || t == "diffuse" || t == "specular") return t;
      }
    // The reflection vector put back where the student's code has a name of its own that names
    // no term (a halfway vector `H = normalize(L + V)`): the reflection.
    if (of_statement != "output" && r.replacement.find("reflect(") != std::string::npos && !r.removed.empty() &&
        first_term(r.removed).empty())
      return "reflection";
    // Only the exponent taken out (`pow(spec, SHININESS)` -> `spec`): the shininess, applied twice.
    if ((r.op == "restore-statement" || r.op == "restore-call") && r.added.empty() && !r.removed.empty() &&
        first_term(r.removed) == "shininess")
      return "shininess";
    // One colour swapped for the other beside which it already stands (`d * lightColor *
    // objectColor` -> `d * lightColor * lightColor`): the one taken out was one too many there.
    if (r.op == "other-uniform" && is_colour(colour(r.added)) && beside_itself(r))
      return colour(r.added) == "light-colour" ? "object-colour" : "light-colour";
    if (of_statement == "output" && (rebuilds_output(restored_terms(r, vertex)) ||
                                     std::find(r.removed.begin(), r.removed.end(), "mix") != r.removed.end()))
      return "output";  // the colour put together again, or a mix() taken out
    if (of_statement == "output" && r.op == "add-factor" && r.reused && colour(r.added) == "object-colour")
      return "output";  // objectColor multiplied into a term added after the product with it
    std::string c = colour(r.added);
    if (c.empty()) c = colour(r.removed);
    if (!c.empty()) return c;
    if (of_statement == "output" && (r.op == "add-factor" || r.op == "remove-factor")) {
      // A material colour multiplied into (or missing from) the final colour acts as the object's colour.
      for (const auto* names : {&r.added, &r.removed})
        for (const std::string& n : *names)
          if (n.find('.') != std::string::npos) return "object-colour";
    }
    if (of_statement == "output" && (r.op == "restore-statement" || r.op == "remove-term")) {
      // A term put back into, or taken out of, the final sum.
      const std::string t = first_term(r.op == "remove-term" ? r.removed : r.added);
      if (t == "ambient" || t == "diffuse" || t == "specular") return t;
    }
    if (!vertex && (r.op == "restore-statement" || r.op == "restore-call")) {
      // FragPos put back beside the light's (or the camera's) position: the direction they make.
      bool frag_pos = false;
      for (const std::string& n : r.added) frag_pos = frag_pos || term_of_name(n) == "position";
      for (const Token& t : tokenize(r.replacement)) {
        const std::string term = t.kind == Token::ident ? term_of_name(t.text) : "";
        if (frag_pos && (term == "light-direction" || term == "view-direction")) return term;
      }
    }
    if ((r.op == "restore-statement" || r.op == "restore-call") && !r.added.empty() && !r.removed.empty()) {
      // One name swapped for another of one term (lightPos for lightDir): that term.
      std::set<std::string> terms;
      for (const auto* names : {&r.added, &r.removed})
        for (const std::string& n : *names)
          if (!term_of_name(n).empty()) terms.insert(term_of_name(n));
      if (terms.size() == 1) return *terms.begin();
    }
    return of_statement;
  }
  if (r.op == "matrix-order" || r.op == "insert-matrix" || r.op == "restore-layout") return "position";
  if (r.op == "insert-statement" && r.added.size() > 1) {  // an accumulation put back
    if (r.replacement.find("*=") != std::string::npos) {  // diffuse *= attenuation (drop-scaling's inverse)
      for (size_t k = 1; k < r.added.size(); ++k)
        if (term_of_name(r.added[k]) == "spotlight-edge") return "spotlight-edge";
      return "attenuation";
    }
    // result += CalcSpotLight(...): a light put back into the sum (drop-light's inverse).
    if (term_of_name(r.added[0]) == "output" && r.replacement.find('(') != std::string::npos && light_calls(r.text) >= 2)
      return "lights";
  }
  if (r.op == "insert-statement") {
    const std::string t = first_term(r.added);
    return t.empty() ? fallback : t;
  }
  if (r.op == "restore-constant") {
    const std::string accumulated = accumulated_term(r);
    if (!accumulated.empty()) return accumulated;
  }
  if (r.op == "add-call" && !r.added.empty() && r.added[0] == "normalize") {
    // The direction that was not unit length.
    const std::string t = term_of_name(r.replacement.substr(10, r.replacement.size() - 11));
    if (!t.empty() && t != "position") return t;
  }
  return of_statement;
}

// The phrase of cause_names.h: the edit, its place and the places of its copies.
std::string edit_phrase(const std::string& original, const Repair& edit, const std::string& place) {
  const Repair r = as_quoted(original, edit);
  const std::string here = original.substr(r.begin, r.end - r.begin);
  std::string where = place;
  if (!r.copies.empty()) {  // the same edit made in each copy of the statement
    where += " and on line";
    if (r.copies.size() > 1) where += "s";
    for (size_t k = 0; k < r.copies.size(); ++k) {
      where += k == 0 ? " " : k + 1 == r.copies.size() ? " and " : ", ";
      where += std::to_string(1 + std::count(original.begin(), original.begin() + static_cast<long>(r.copies[k]), '\n'));
    }
  }
  if (r.op == "insert-statement") return code_quote(r.replacement) + " is missing " + where + "; with it";
  if (r.replacement.empty()) return code_quote(here) + " " + where + " is one too many; without it";
  if (!r.one_range && r.copies.empty())
    return code_quote(here) + " " + where + "; with " + code_quote(r.replacement) + " (everywhere)";
  if (!bypassed_terms(edit).empty() && repair_term(edit, false) == "output") {
    const std::vector<std::string> locals = bypassed_locals(edit);
    where += " (the mistake is in what ";
    for (size_t k = 0; k < locals.size(); ++k)
      where += (k == 0 ? "" : k + 1 == locals.size() ? " or " : ", ") + code_quote(locals[k]);
    where += locals.size() > 1 ? " hold)" : " holds)";
  }
  return code_quote(here) + " " + where + "; with " + code_quote(r.replacement);
}

}  // namespace sc
