// A case's `requires:` items and whether a renderer meets them. The case loader
// checks the text; the runner checks it against what the renderer reports.
// Items: a backend name ("osmesa", "egl"), a GL extension ("GL_ARB_gpu_shader_fp64"),
// or a minimum GL version ("gl >= 4.1").
#pragma once
#include <string>
#include <vector>

namespace sc {

// What a renderer offers, as it reports it once its context exists.
struct RendererFacts {
  std::string backend;                  // "osmesa", "egl"
  std::string fingerprint;              // "GL_RENDERER; GL_VERSION"
  int gl_major = 0, gl_minor = 0;
  std::vector<std::string> extensions;  // GL_NUM_EXTENSIONS names
};

bool valid_requirement(const std::string& text, std::string& why);
// False with `why_not` ("needs GL_ARB_x, which llvmpipe (...) does not offer").
bool requirement_met(const std::string& text, const RendererFacts& facts, std::string& why_not);

}  // namespace sc
