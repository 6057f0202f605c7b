#include "explain/term_of_name.h"

#include <algorithm>
#include <cctype>

#include "accuracy/mutator_tokens.h"

namespace sc {
namespace naming {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool has(const std::string& hay, const char* needle) { return lower(hay).find(needle) != std::string::npos; }

std::string term_of_name(const std::string& name) {
  const std::string n = lower(name);
  // The chapters after Materials: texture coordinates, attenuation, the spotlight's cone.
  if (n.find("texcoord") != std::string::npos || n == "uv") return "texture-coordinates";
  if (n.find("attenuation") != std::string::npos || n.find("constant") != std::string::npos ||
      n.find("linear") != std::string::npos || n.find("quadratic") != std::string::npos || n == "distance")
    return "attenuation";
  if (n.find("outercutoff") != std::string::npos || n.find("epsilon") != std::string::npos ||
      n.find("intensity") != std::string::npos)
    return "spotlight-edge";
  if (n.find("cutoff") != std::string::npos || n == "theta") return "spotlight-cutoff";
  if (n.find("shininess") != std::string::npos) return "shininess";
  if (n.find("ambient") != std::string::npos) return "ambient";
  if (n.find("diffuse") != std::string::npos || n == "diff") return "diffuse";
  if (n.find("spec") != std::string::npos) return "specular";
  if (n == "lightcolor" || n == "lightcolour") return "light-colour";
  if (n == "objectcolor" || n == "objectcolour") return "object-colour";
  if (n == "lightpos" || n == "light.position" || n == "lightdir" ||
      n.find("direction") != std::string::npos) return "light-direction";
  if (n == "viewpos" || n == "viewdir") return "view-direction";
  if (n.find("reflect") != std::string::npos || n.find("halfway") != std::string::npos) return "reflection";
  if (n == "norm" || n == "normal" || n == "anormal") return "normal";
  if (n == "fragpos" || n == "model" || n == "view" || n == "projection" || n == "gl_position" || n == "apos")
    return "position";
  if (n == "fragcolor" || n == "result") return "output";
  return "";
}

int light_calls(const std::string& text) {
  const std::vector<Token> t = tokenize(text);
  int n = 0;
  for (size_t k = 1; k + 1 < t.size(); ++k)
    if (t[k].kind == Token::ident && t[k + 1].text == "(" && lower(t[k].text).find("light") != std::string::npos &&
        (t[k - 1].kind == Token::punct || t[k - 1].text == "return"))
      ++n;
  return n;
}

}  // namespace naming
}  // namespace sc
