#include "core/requirement.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace sc {
namespace {

const char* const kBackends[] = {"osmesa", "egl"};

bool is_backend(const std::string& t) {
  return std::any_of(std::begin(kBackends), std::end(kBackends), [&](const char* b) { return t == b; });
}

bool is_extension(const std::string& t) {
  if (t.size() < 4 || t.compare(0, 3, "GL_") != 0) return false;
  return std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

// "gl >= 4.1" -> 4, 1
bool gl_version(const std::string& t, int& major, int& minor) {
  char tail = 0;
  return std::sscanf(t.c_str(), " gl >= %d.%d %c", &major, &minor, &tail) == 2 && major >= 1 && major <= 9 &&
         minor >= 0 && minor <= 9;
}

}  // namespace

bool valid_requirement(const std::string& text, std::string& why) {
  int major = 0, minor = 0;
  if (is_backend(text) || is_extension(text) || gl_version(text, major, minor)) return true;
  why = "unknown requirement '" + text + "' (a backend: osmesa, egl; a GL extension: GL_...; or 'gl >= X.Y')";
  return false;
}

bool requirement_met(const std::string& text, const RendererFacts& f, std::string& why_not) {
  int major = 0, minor = 0;
  if (is_backend(text)) {
    if (f.backend == text) return true;
    why_not = "needs the " + text + " renderer; this run uses " + f.backend;
    return false;
  }
  if (gl_version(text, major, minor)) {
    if (f.gl_major > major || (f.gl_major == major && f.gl_minor >= minor)) return true;
    why_not = "needs GL " + std::to_string(major) + "." + std::to_string(minor) + "; " + f.fingerprint + " offers " +
              std::to_string(f.gl_major) + "." + std::to_string(f.gl_minor);
    return false;
  }
  if (std::find(f.extensions.begin(), f.extensions.end(), text) != f.extensions.end()) return true;
  why_not = "needs " + text + ", which " + f.fingerprint + " does not offer";
  return false;
}

}  // namespace sc
