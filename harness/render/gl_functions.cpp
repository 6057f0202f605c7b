#include "render/gl_functions.h"

#include "render/gl_context.h"

namespace sc {

bool load_gl_functions(const GlContext& ctx, GlFunctions& gl, std::string& error) {
#define SC_GL_LOAD(type, name)                                                   \
  gl.name = reinterpret_cast<type>(ctx.proc("gl" #name));                        \
  if (!gl.name) {                                                                \
    error = ctx.describe() + " has no gl" #name;                                 \
    return false;                                                                \
  }
  SC_GL_FUNCTIONS(SC_GL_LOAD)
#undef SC_GL_LOAD
  return true;
}

}  // namespace sc
