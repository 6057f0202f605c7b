// One place that turns a RendererConfig into a Renderer (run, grade, accuracy).
// The spec text (--renderer) is parsed in renderer_spec.cpp; the backend choice
// is open_gl_context's (gl_context.cpp).
#include <cstdlib>
#include <string>

#include "render/gl_context.h"
#include "render/gl_renderer.h"
#include "render/renderer.h"

namespace sc {

std::unique_ptr<Renderer> make_renderer(const RendererConfig& config, std::string& error) {
  // Mesa reads these when the context is created; this runs in the process that draws.
  if (!config.driver.empty()) ::setenv("GALLIUM_DRIVER", config.driver.c_str(), 1);
  if (config.threads >= 0) ::setenv("LP_NUM_THREADS", std::to_string(config.threads).c_str(), 1);
  std::unique_ptr<GlContext> context = open_gl_context(config, error);
  if (!context) return nullptr;
  return make_gl_renderer(std::move(context), error);
}

}  // namespace sc
