#include "grade/integrity.h"

#include <cctype>
#include <unordered_set>

namespace sc::grade {
namespace {

// Words kept as they are: keywords, types, qualifiers and built-in functions.
// Anything else is a name the student chose (or the interface's), and names
// are what a copier changes first.
const std::unordered_set<std::string>& glsl_words() {
  static const std::unordered_set<std::string> words = {
      "attribute", "const", "uniform", "varying", "layout", "centroid", "flat", "smooth", "noperspective",
      "break", "continue", "do", "for", "while", "switch", "case", "default", "if", "else", "in", "out",
      "inout", "float", "int", "uint", "void", "bool", "true", "false", "invariant", "discard", "return",
      "mat2", "mat3", "mat4", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "bvec2", "bvec3", "bvec4",
      "uvec2", "uvec3", "uvec4", "sampler2D", "samplerCube", "struct", "precision", "highp", "mediump", "lowp",
      "location", "version", "core", "define", "ifdef", "ifndef", "endif", "include",
      "radians", "degrees", "sin", "cos", "tan", "asin", "acos", "atan", "pow", "exp", "log", "exp2", "log2",
      "sqrt", "inversesqrt", "abs", "sign", "floor", "ceil", "fract", "mod", "min", "max", "clamp", "mix",
      "step", "smoothstep", "length", "distance", "dot", "cross", "normalize", "faceforward", "reflect",
      "refract", "transpose", "inverse", "determinant", "texture", "isnan", "isinf", "main",
      "gl_Position", "gl_FragCoord", "gl_FragColor", "gl_FrontFacing"};
  return words;
}

std::vector<std::string> tokens(const std::string& s, bool anonymise) {
  std::vector<std::string> out;
  size_t i = 0, n = s.size();
  while (i < n) {
    char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '/' && i + 1 < n && s[i + 1] == '/') {
      while (i < n && s[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < n && s[i + 1] == '*') {
      size_t e = s.find("*/", i + 2);
      i = e == std::string::npos ? n : e + 2;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t b = i;
      while (i < n && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
      std::string w = s.substr(b, i - b);
      out.push_back(anonymise && !glsl_words().count(w) ? "$" : w);
    } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      size_t b = i;
      while (i < n && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '.')) ++i;
      out.push_back(s.substr(b, i - b));
    } else {
      out.push_back(std::string(1, c));
      ++i;
    }
  }
  return out;
}

uint64_t hash_words(const std::vector<std::string>& t, size_t from, size_t count) {
  uint64_t h = 1469598103934665603ull;
  for (size_t k = from; k < from + count; ++k) {
    for (unsigned char c : t[k]) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0x1f) * 1099511628211ull;
  }
  return h;
}

}  // namespace

std::string normalize_source(const std::string& text, bool anonymise) {
  std::string out;
  for (const std::string& t : tokens(text, anonymise)) out += (out.empty() ? "" : " ") + t;
  return out;
}

Fingerprint fingerprint(const std::string& text) {
  constexpr size_t k = 8;
  std::vector<std::string> t = tokens(text, true);
  Fingerprint f;
  for (size_t i = 0; i + k <= t.size(); ++i) f.insert(hash_words(t, i, k));
  return f;
}

std::vector<SimilarPair> similar_pairs(const std::vector<Fingerprint>& prints, const Fingerprint& base,
                                       double threshold, size_t min_shared) {
  std::vector<Fingerprint> own;
  own.reserve(prints.size());
  for (const Fingerprint& p : prints) {
    Fingerprint f;
    for (uint64_t h : p)
      if (!base.count(h)) f.insert(h);
    own.push_back(std::move(f));
  }
  std::vector<SimilarPair> out;
  for (size_t a = 0; a < own.size(); ++a)
    for (size_t b = a + 1; b < own.size(); ++b) {
      if (own[a].empty() || own[b].empty()) continue;
      size_t shared = 0;
      for (uint64_t h : own[a]) shared += own[b].count(h);
      size_t uni = own[a].size() + own[b].size() - shared;
      double sim = uni ? static_cast<double>(shared) / static_cast<double>(uni) : 0;
      if (sim >= threshold && shared >= min_shared) out.push_back({a, b, sim, shared});
    }
  return out;
}

}  // namespace sc::grade
