// --renderer's text <-> RendererConfig. In sc_glcontext with the backend choice,
// which also reads $SHADERCHECK_RENDERER through it.
#include <string>

#include "render/renderer.h"

namespace sc {

bool parse_renderer_spec(const std::string& text, RendererConfig& out, std::string& error) {
  RendererConfig c = out;
  c.device = -1;
  if (text == "auto") {
    c.backend = RendererConfig::Backend::automatic;
  } else if (text == "osmesa") {
    c.backend = RendererConfig::Backend::osmesa;
  } else if (text == "egl") {
    c.backend = RendererConfig::Backend::egl;
  } else if (text.rfind("egl:", 0) == 0) {
    std::string rest = text.substr(4);
    if (rest.rfind("device", 0) == 0) rest = rest.substr(6);
    while (!rest.empty() && rest.front() == ' ') rest.erase(rest.begin());
    if (rest.empty() || rest.size() > 4 || rest.find_first_not_of("0123456789") != std::string::npos) {
      error = "'" + text + "': expected egl:device N with N a device index";
      return false;
    }
    c.backend = RendererConfig::Backend::egl;
    c.device = std::stoi(rest);
  } else {
    error = "'" + text + "': expected auto, osmesa, egl or egl:device N";
    return false;
  }
  out = c;
  return true;
}

std::string renderer_spec(const RendererConfig& c) {
  switch (c.backend) {
    case RendererConfig::Backend::automatic: return "auto";
    case RendererConfig::Backend::osmesa: return "osmesa";
    case RendererConfig::Backend::egl:
      return c.device >= 0 ? "egl:device " + std::to_string(c.device) : "egl";
  }
  return "auto";
}

}  // namespace sc
