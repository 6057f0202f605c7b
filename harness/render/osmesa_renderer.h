// The OSMesa backend. Callers outside render/ use make_renderer (renderer.h).
#pragma once
#include <memory>
#include <string>

#include "render/renderer.h"

namespace sc {

// Returns null and sets `error` if no context can be made.
std::unique_ptr<Renderer> make_osmesa_renderer(std::string& error);

}  // namespace sc
