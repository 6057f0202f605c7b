// The context factories behind open_gl_context (render-internal). Each is
// defined in its backend's file, compiled only when the backend's headers were
// found at configure time (SC_HAVE_OSMESA, SC_HAVE_EGL).
#pragma once
#include <memory>
#include <string>

#include "render/gl_context.h"

namespace sc {

// A current OSMesa 3.3 core context (on a 16x16 dummy buffer: drawing goes to FBOs).
std::unique_ptr<GlContext> create_osmesa_context(std::string& error);
// A current EGL 3.3 core context without a surface: `device` < 0 on the
// surfaceless platform (EGL_MESA_platform_surfaceless), else on EGL device
// `device` (EGL_EXT_platform_device).
std::unique_ptr<GlContext> create_egl_context(int device, std::string& error);

}  // namespace sc
