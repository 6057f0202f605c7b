#include "explain/chapter_names.h"

#include <algorithm>

#include "accuracy/mutator_tokens.h"
#include "explain/term_of_name.h"

namespace sc {

using namespace naming;  // NOLINT: this file is the names' other user (term_of_name.h)

namespace {

// The map a sampler name stands for: material.diffuse -> diffuse-map.
std::string map_term(const std::string& text) {
  const std::string n = lower(text);
  if (n.find("specular") != std::string::npos) return "specular-map";
  if (n.find("diffuse") != std::string::npos) return "diffuse-map";
  return "";
}

// The sampler a texture() call in `text` reads ("material.specular"), or "".
std::string sampler_in(const std::string& text) {
  const size_t at = text.find("texture(");
  if (at == std::string::npos) return "";
  const size_t b = at + 8, e = text.find_first_of(",)", b);
  return e == std::string::npos ? "" : text.substr(b, e - b);
}

}  // namespace

bool name_chapter_cause(const Mutant& m, const std::string& lhs, const std::string& where, CauseName& c) {
  if (m.op == "swap-texcoords" || m.op == "flip-texcoords" || m.op == "drop-texcoords") {
    c.term = "texture-coordinates";
    const char* what = m.op == "swap-texcoords" ? "swapped (s and t exchanged)"
                       : m.op == "flip-texcoords" ? "flipped (1 - t)"
                                                  : "not passed on (every fragment reads one texel)";
    c.phrase = "the texture coordinates are " + std::string(what) + ": " + code_quote(m.after) + " instead of " +
               code_quote(m.before) + where;
    return true;
  }
  if (m.op == "drop-map") {
    const std::string sampler = sampler_in(m.before);
    c.term = map_term(sampler).empty() ? "diffuse-map" : map_term(sampler);
    c.phrase = "the " + std::string(c.term == "specular-map" ? "specular" : "diffuse") + " map is not used (" +
               code_quote(m.before) + " reads as white, " + code_quote(m.after) + ")" + where;
    return true;
  }
  if (m.op == "swap-uniform" && (m.context.find("texture(") != std::string::npos) && !map_term(m.before).empty() &&
      !map_term(m.after).empty() && sampler_in(m.context).find(m.before) != std::string::npos) {
    c.term = map_term(m.before);
    c.phrase = "the " + std::string(c.term == "specular-map" ? "specular" : "diffuse") + " map is replaced by " +
               code_quote(m.after) + " (" + code_quote(m.after) + " sampled where " + code_quote(m.before) + " belongs)" + where;
    return true;
  }
  if (m.op == "drop-negation") {
    c.term = term_of_name(m.after).empty() ? "light-direction" : term_of_name(m.after);
    if (c.term == "spotlight-cutoff" || has(m.context, "theta")) c.term = "spotlight-cutoff";
    else c.term = "light-direction";
    c.phrase = code_quote(m.before) + " is not negated (" + code_quote(m.after) + "): the light direction points from the "
               "light into the scene, so the direction towards the light is its negation" + where;
    return true;
  }
  if (m.op == "flip-compare") {
    c.term = "spotlight-cutoff";
    c.phrase = "the cut-off is compared the wrong way (" + code_quote(m.after) + " instead of " + code_quote(m.before) +
               "): cosines grow towards the cone's axis, so inside the cone is theta > cutOff" + where;
    return true;
  }
  if (m.op == "cutoff-angle") {
    c.term = has(m.before, "outer") || has(m.context, "epsilon") || has(m.context, "intensity") ? "spotlight-edge"
                                                                                             : "spotlight-cutoff";
    c.phrase = "the cut-off is used as an angle (" + code_quote(m.after) + "): cutOff holds the cosine of the angle, "
               "compared with the cosine theta" + where;
    return true;
  }
  if (m.op == "drop-scaling") {
    const std::string t = term_of_name(m.before.substr(m.before.find("*=") + 2));
    c.term = t == "spotlight-edge" ? "spotlight-edge" : "attenuation";
    c.phrase = code_quote(m.before) + " is left out: " +
               (c.term == "attenuation" ? "the attenuation is not applied to " : "the spotlight's intensity is not applied to ") +
               code_quote(lhs.empty() ? m.before.substr(0, m.before.find(' ')) : lhs);
    return true;
  }
  if (m.op == "drop-light" || m.op == "loop-off-by-one") {
    c.term = "lights";
    c.phrase = m.op == "drop-light" ? "a light is left out of the sum: " + code_quote(m.before) + where
                                    : "the light loop runs over one light too few (" + code_quote(m.after) + " instead of " +
                                          code_quote(m.before) + ")" + where;
    return true;
  }
  if (m.op == "swap-uniform" || m.op == "swap-sub" || m.op == "drop-call" || m.op == "scale-literal" ||
      m.op == "drop-factor" || m.op == "drop-term") {
    // Attenuation coefficients swapped, epsilon reversed, the intensity not clamped, ...
    std::string t;
    for (const std::string& name : {m.before, m.after, lhs}) {
      const std::string x = term_of_name(name);
      if (x == "attenuation" || x == "spotlight-edge" || x == "spotlight-cutoff" || x == "texture-coordinates")
        t = x;
      if (!t.empty()) break;
    }
    if (t.empty()) {
      const std::string ctx = lower(m.context);
      if (ctx.find("attenuation") != std::string::npos && m.op != "drop-term") t = "attenuation";
      else if ((ctx.find("intensity") != std::string::npos || ctx.find("epsilon") != std::string::npos) &&
               m.op != "drop-term")
        t = "spotlight-edge";
    }
    if (t.empty()) return false;
    c.term = t;
    if (m.op == "swap-uniform") c.phrase = code_quote(m.after) + " is used where " + code_quote(m.before) + " belongs" + where;
    else if (m.op == "swap-sub") c.phrase = code_quote(m.before) + " is reversed (" + code_quote(m.after) + ")" + where;
    else if (m.op == "drop-call")
      c.phrase = code_quote(m.before.substr(0, m.before.find('(')) + "()") + " is missing around " + code_quote(m.after) + where;
    else if (m.op == "scale-literal") c.phrase = "the constant " + code_quote(m.before) + " is wrong" + where;
    else c.phrase = code_quote(m.before) + " differs (like " + code_quote(m.after) + ")" + where;
    return true;
  }
  return false;
}

std::string chapter_repair_term(const Repair& r) {
  std::vector<std::string> names = r.added;
  names.insert(names.end(), r.removed.begin(), r.removed.end());
  // The lights are a term where the shader sums several light functions' results (the
  // multiple-lights chapter); a one-light shader's helper `calcLight(...)` is not.
  const bool several_lights = light_calls(r.text) >= 2;
  // Which light a light function is given (`pointLights[i]` for `pointLights[0]`): the lights.
  if (several_lights && lower(r.inside).find("light") != std::string::npos) return "lights";
  // A light function's call put back (`vec3 result = CalcDirLight(...)` for `vec3(0.0)`): a light
  // left out of the sum, as drop-light's inverse is named.
  const std::vector<Token> put_tokens = tokenize(r.replacement);
  for (size_t k = 0; k + 1 < put_tokens.size(); ++k)
    if (several_lights && put_tokens[k].kind == Token::ident && put_tokens[k + 1].text == "(" &&
        lower(put_tokens[k].text).find("light") != std::string::npos &&
        std::find(r.removed.begin(), r.removed.end(), put_tokens[k].text) == r.removed.end() &&
        r.op != "restore-loop")
      return "lights";
  const bool sampling = r.inside == "texture" || std::find(names.begin(), names.end(), "texture") != names.end();
  // A map used or left out: the sampler of the texture() call the edit puts in (else takes
  // out); a sampler swapped inside texture(): the one put in.
  const std::string put_sampler = sampler_in(r.replacement);
  if (!put_sampler.empty() && !map_term(put_sampler).empty()) return map_term(put_sampler);
  if (sampling)
    for (const auto* list : {&r.added, &r.removed})
      for (const std::string& n : *list)
        if (!map_term(n).empty()) return map_term(n);
  if (r.inside == "texture" && !map_term(r.replacement).empty()) return map_term(r.replacement);
  // The coordinates changed and nothing else: texture coordinates.
  bool coords = false, other = false;
  for (const std::string& n : names) {
    const std::string t = term_of_name(n);
    if (t == "texture-coordinates") coords = true;
    else if (!t.empty()) other = true;
  }
  const std::vector<Token> put = tokenize(r.replacement);
  for (const Token& t : put)
    if (t.kind == Token::ident && term_of_name(t.text) == "texture-coordinates") coords = true;
  if (coords && !other) return "texture-coordinates";
  // A cone's cut-off, its soft edge, the attenuation: any name of theirs the edit touches.
  for (const char* term : {"spotlight-edge", "spotlight-cutoff", "attenuation"})
    for (const std::string& n : names)
      if (term_of_name(n) == term) return term;
  for (const char* term : {"spotlight-edge", "spotlight-cutoff"})  // the soft edge's names first
    for (const Token& t : put)
      if (t.kind == Token::ident && term_of_name(t.text) == term) return term;
  return "";
}

}  // namespace sc
