// Backend choice and the checks every context passes before anyone draws.
#include "render/gl_context.h"

#include <GL/glcorearb.h>

#include <cstdio>
#include <cstdlib>

#include "render/gl_backends.h"
#include "render/gl_library.h"

namespace sc {
namespace {

// The context made current last on this thread through GlContext::make_current,
// the only one any backend thinks is current (the others were released).
thread_local GlContext* t_current = nullptr;

bool version_ok(GlContext& ctx, std::string& error) {
  // glGetString is GL 1.0: there in every context, so its pointer is safe to call.
  auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(ctx.proc("glGetString"));
  const char* v = get_string ? reinterpret_cast<const char*>(get_string(GL_VERSION)) : nullptr;
  int major = 0, minor = 0;
  if (!v || !parse_gl_version(v, major, minor) || major * 10 + minor < 33) {
    error = ctx.describe() + ": GL version '" + (v ? v : "none") + "', need desktop OpenGL 3.3 core";
    return false;
  }
  return true;
}

}  // namespace

GlContext::~GlContext() {
  if (t_current == this) t_current = nullptr;
}

bool GlContext::make_current(std::string& error) {
  if (t_current == this) return true;
  if (t_current) {
    t_current->deactivate();
    t_current = nullptr;
  }
  if (!activate(error)) {
    t_current = nullptr;
    return false;
  }
  t_current = this;
  return true;
}

void GlContext::released() { t_current = nullptr; }

void preload_gl_libraries() {
  std::string ignored;
  if (built_with_osmesa()) GlLibrary::open(kOsmesaSoname, kOsmesaInstall, ignored);
  if (built_with_egl()) {
    GlLibrary::open(kEglSoname, kEglInstall, ignored);
    GlLibrary::open(kMesaEglVendorSoname, kEglInstall, ignored);
  }
}

bool built_with_osmesa() {
#ifdef SC_HAVE_OSMESA
  return true;
#else
  return false;
#endif
}

bool built_with_egl() {
#ifdef SC_HAVE_EGL
  return true;
#else
  return false;
#endif
}

bool parse_gl_version(const char* text, int& major, int& minor) {
  if (!text) return false;
  int a = 0, b = 0;
  char dot = 0;
  if (std::sscanf(text, "%d%c%d", &a, &dot, &b) != 3 || dot != '.') return false;
  major = a;
  minor = b;
  return true;
}

bool backends_to_try(const RendererConfig& config, const char* env_spec, std::vector<RendererConfig>& out,
                     std::string& error) {
  out.clear();
  RendererConfig c = config;
  if (c.backend == RendererConfig::Backend::automatic && env_spec && *env_spec) {
    std::string why;
    if (!parse_renderer_spec(env_spec, c, why)) {
      error = "SHADERCHECK_RENDERER: " + why;
      return false;
    }
  }
  RendererConfig osmesa = c, egl = c;
  osmesa.backend = RendererConfig::Backend::osmesa;
  osmesa.device = -1;
  egl.backend = RendererConfig::Backend::egl;
  switch (c.backend) {
    case RendererConfig::Backend::osmesa:
      if (!built_with_osmesa()) {
        error = "this build has no OSMesa backend (configure it with libosmesa6-dev installed), use --renderer egl";
        return false;
      }
      out.push_back(osmesa);
      return true;
    case RendererConfig::Backend::egl:
      if (!built_with_egl()) {
        error = "this build has no EGL backend (configure it with libegl-dev installed), use --renderer osmesa";
        return false;
      }
      out.push_back(egl);
      return true;
    case RendererConfig::Backend::automatic:
      // OSMesa first: the goldens were blessed through it, and its context costs
      // ~4 ms against EGL's ~37 ms (both draw the same llvmpipe bits).
      if (built_with_osmesa()) out.push_back(osmesa);
      if (built_with_egl()) out.push_back(egl);
      return true;
  }
  return true;
}

std::unique_ptr<GlContext> open_gl_context(const RendererConfig& config, std::string& error) {
  std::vector<RendererConfig> order;
  if (!backends_to_try(config, std::getenv("SHADERCHECK_RENDERER"), order, error)) return nullptr;
  std::string last, all;  // the reasons, when no backend works
  for (const RendererConfig& c : order) {
    last.clear();
    std::unique_ptr<GlContext> ctx = c.backend == RendererConfig::Backend::osmesa
                                         ? create_osmesa_context(last)
                                         : create_egl_context(c.device, last);
    if (ctx && version_ok(*ctx, last)) return ctx;
    all += (all.empty() ? "" : "; ") + renderer_spec(c) + ": " + last;
  }
  if (order.empty()) error = "this build has no GL backend";
  else error = order.size() == 1 ? last : "no GL context could be made (" + all + ")";
  return nullptr;
}

#ifndef SC_HAVE_OSMESA
std::unique_ptr<GlContext> create_osmesa_context(std::string& error) {
  error = "this build has no OSMesa backend";
  return nullptr;
}
#endif

#ifndef SC_HAVE_EGL
std::unique_ptr<GlContext> create_egl_context(int, std::string& error) {
  error = "this build has no EGL backend";
  return nullptr;
}
bool list_egl_devices(std::vector<EglDevice>& out, std::string& error) {
  out.clear();
  error = "this build has no EGL backend";
  return false;
}
#endif

}  // namespace sc
