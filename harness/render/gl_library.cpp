#include "render/gl_library.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>

namespace sc {
namespace {

std::atomic<bool> g_exiting{false};

void mark_exiting() { g_exiting = true; }

}  // namespace

bool GlLibrary::exiting() { return g_exiting; }

const GlLibrary* GlLibrary::open(const char* soname, const char* install_hint, std::string& error) {
  static std::mutex mu;
  static std::map<std::string, std::unique_ptr<GlLibrary>> loaded;  // never closed (see the header)
  std::lock_guard<std::mutex> lock(mu);
  auto it = loaded.find(soname);
  if (it != loaded.end()) return it->second.get();
  // RTLD_LOCAL: libOSMesa exports every gl* symbol; they must not capture another
  // library's calls. RTLD_NOW: a broken install fails here, not in the middle of a draw.
  void* h = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char* why = ::dlerror();
    error = std::string("cannot load ") + soname + " (" + install_hint + "): " + (why ? why : "unknown reason");
    return nullptr;
  }
  // Registered after the library's own static destructors, so it runs before them
  // at exit (see exiting()).
  std::atexit(mark_exiting);
  auto lib = std::unique_ptr<GlLibrary>(new GlLibrary(soname, h));
  const GlLibrary* out = lib.get();
  loaded.emplace(soname, std::move(lib));
  return out;
}

void* GlLibrary::symbol(const char* name) const { return ::dlsym(handle_, name); }

}  // namespace sc
