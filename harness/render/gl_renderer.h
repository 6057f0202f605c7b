// The Renderer over a GL context (render-internal: callers use make_renderer).
#pragma once
#include <memory>
#include <string>

#include "render/gl_context.h"
#include "render/renderer.h"

namespace sc {

// Takes a current GL 3.3 core context (open_gl_context) and sets up the cube,
// its vertex array and the state every frame shares. Null with `error` when the
// context lacks an entry point or set-up raises a GL error.
std::unique_ptr<Renderer> make_gl_renderer(std::unique_ptr<GlContext> context, std::string& error);

}  // namespace sc
