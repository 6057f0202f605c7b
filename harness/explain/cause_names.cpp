#include "explain/cause_names.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace sc {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool has(const std::string& hay, const char* needle) { return lower(hay).find(needle) != std::string::npos; }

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

// The term a name (a uniform, a local) belongs to.
std::string term_of_name(const std::string& name) {
  const std::string n = lower(name);
  if (n.find("shininess") != std::string::npos) return "shininess";
  if (n.find("ambient") != std::string::npos) return "ambient";
  if (n.find("diffuse") != std::string::npos || n == "diff") return "diffuse";
  if (n.find("spec") != std::string::npos) return "specular";
  if (n == "lightcolor") return "light-colour";
  if (n == "objectcolor") return "object-colour";
  if (n == "lightpos" || n == "light.position" || n == "lightdir") return "light-direction";
  if (n == "viewpos" || n == "viewdir") return "view-direction";
  if (n == "reflectdir") return "reflection";
  if (n == "norm" || n == "normal" || n == "anormal") return "normal";
  if (n == "fragpos" || n == "model" || n == "view" || n == "projection" || n == "gl_position" || n == "apos")
    return "position";
  return "";
}

std::string code(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '\n' ? ' ' : c;
  return "`" + o + "`";
}

}  // namespace

const std::vector<std::string>& cause_terms() {
  static const std::vector<std::string> t = {"ambient", "diffuse", "specular", "shininess", "light-colour",
                                             "object-colour", "light-direction", "view-direction", "reflection",
                                             "normal", "position", "output"};
  return t;
}

CauseName name_cause(const Mutant& m, const std::string& shader_file) {
  const std::string file = std::filesystem::path(shader_file).filename().string();
  const std::string lhs = assigned(m.context);
  const std::string where = " (in " + code(m.context) + ")";
  CauseName c;
  c.term = term_of_name(lhs);

  if (m.op == "drop-term") {
    // The term that is missing: the identifiers of `before` that `after` lost.
    std::string missing = m.before;
    for (size_t at = 0; (at = missing.find(m.after, at)) != std::string::npos && !m.after.empty();) {
      missing.erase(at, m.after.size());
      break;
    }
    std::string t = term_of_name(missing);
    for (const char* w : {"ambient", "diffuse", "specular"})
      if (has(missing, w)) t = w;
    if (!t.empty()) c.term = t;
    c.phrase = "the " + (t.empty() ? std::string("term ") + code(missing) : c.term + " term") + " is left out of " +
               code(m.before);
  } else if (m.op == "drop-factor") {
    std::string lost = m.before;
    size_t at = lost.find(m.after);
    if (at != std::string::npos) lost.erase(at, m.after.size());
    // "lightColor * " or " * light.diffuse": the name that was left out.
    std::string name;
    for (char ch : lost)
      if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.') name += ch;
    const std::string t = term_of_name(name);
    if (has(m.before, "anormal") && has(name, "inverse")) {
      c.term = "normal";
      c.phrase = "the normals are not transformed by the normal matrix (" + code(m.after) + " instead of " +
                 code(m.before) + ")";
    } else if (name == "model") {
      c.term = "position";
      c.phrase = "the position is not transformed by the model matrix (" + code(m.after) + " instead of " +
                 code(m.before) + ")";
    } else {
      if (t == "light-colour" || t == "object-colour") c.term = t;
      else if (c.term.empty()) c.term = t;
      c.phrase = code(name) + " is left out of " + code(m.before) + where;
    }
  } else if (m.op == "const-vector") {
    std::string t = term_of_name(m.before);
    c.term = t.empty() ? c.term : t;
    c.phrase = code(m.before) + " is not used: the render looks as if it were white, vec3(1.0)" + where;
  } else if (m.op == "swap-uniform") {
    std::string t = term_of_name(m.after) == term_of_name(m.before) ? c.term : term_of_name(m.before);
    if (c.term.empty() || lhs == "result" || lhs == "FragColor") c.term = t.empty() ? c.term : t;
    c.phrase = code(m.after) + " is used where " + code(m.before) + " belongs" + where;
  } else if (m.op == "exponent" || (m.op == "scale-literal" && has(m.context, "pow("))) {
    bool exponent = m.op == "exponent" || m.context.find(m.before) > m.context.find(',');
    c.term = exponent ? "shininess" : c.term;
    c.phrase = exponent ? "the shininess (the exponent of pow) is wrong: " + code(m.before) + " acts like " +
                              code(m.after)
                        : "the constant " + code(m.before) + " is wrong" + where;
  } else if (m.op == "scale-literal") {
    if (has(m.context, "vec4(apos")) c.term = "position";
    if (lhs == "FragColor") c.term = "output";
    c.phrase = "the constant " + code(m.before) + " is wrong" + where;
  } else if (m.op == "drop-call") {
    const std::string f = m.before.substr(0, m.before.find('('));
    if (f == "normalize" && has(m.after, "normal")) c.term = "normal";
    if (f == "transpose" || f == "inverse") c.term = "normal";
    c.phrase = code(f + "()") + " is missing around " + code(m.after) + where;
  } else if (m.op == "negate-arg" || m.op == "swap-args") {
    c.term = "reflection";
    c.phrase = "the reflection vector is wrong: " + code(m.after) + " instead of " + code(m.before) +
               " (reflect() wants the incoming direction, -lightDir, and the normal)";
  } else if (m.op == "swap-sub") {
    c.phrase = code(m.before) + " is reversed (" + code(m.after) + ")" + where;
  } else if (m.op == "swap-direction") {
    c.phrase = code(m.after) + " is used where " + code(m.before) + " belongs" + where;
  } else if (m.op == "view-space") {
    c.term = "position";
    c.phrase = "the position is in view space instead of world space (" + code(m.after) + "): lighting needs "
               "model * position only";
  } else if (m.op == "clamp-sum") {
    c.phrase = "the sum is clamped to 1 before it is multiplied (" + code(m.after) + ")" + where;
  } else {
    c.phrase = code(m.before) + " differs (like " + code(m.after) + ")" + where;
  }
  if (c.term.empty()) c.term = lhs == "FragColor" || lhs == "result" ? "output" : "position";
  (void)file;
  return c;
}

}  // namespace sc
