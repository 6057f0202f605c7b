#include "image/image_module.h"

#include <dlfcn.h>
#include <limits.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <vector>

namespace sc {
namespace {

struct ModuleState {
  std::once_flag once;
  const ImageModuleApi* api = nullptr;
  std::string error;
};

ModuleState& state() {
  static ModuleState s;
  return s;
}

std::string executable_dir() {
  char buf[PATH_MAX];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "";
  std::string self(buf, static_cast<size_t>(n));
  return self.substr(0, self.rfind('/') + 1);
}

}  // namespace

std::vector<std::string> image_module_places() {
  std::vector<std::string> places;
  if (const char* env = std::getenv("SHADERCHECK_IMAGE_MODULE"); env && *env) {
    places.push_back(env);
  } else {
    const std::string dir = executable_dir();
    places.push_back(dir + kImageModuleFile);
    places.push_back(dir + "../lib/shadercheck/" + kImageModuleFile);
  }
  return places;
}

namespace {

void load(ModuleState& s) {
  const std::vector<std::string> places = image_module_places();
  std::string tried;
  for (const std::string& path : places) {
    if (::access(path.c_str(), F_OK) != 0) {
      tried += (tried.empty() ? "" : ", ") + path + " (not found)";
      continue;
    }
    // RTLD_LOCAL: OpenImageIO's symbols stay out of the global namespace.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = ::dlerror();
      tried += (tried.empty() ? "" : ", ") + path + " (" + (e ? e : "dlopen failed") + ")";
      continue;
    }
    using Entry = const ImageModuleApi* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, kImageModuleEntry));
    const ImageModuleApi* api = entry ? entry() : nullptr;
    if (!api || api->abi != image_module_abi()) {
      tried += (tried.empty() ? "" : ", ") + path + " (not a module of this build of shadercheck)";
      ::dlclose(handle);
      continue;
    }
    s.api = api;  // never unloaded: OpenImageIO keeps global state
    return;
  }
  s.error = std::string("the image module ") + kImageModuleFile + " could not be loaded: " + tried +
            " (set SHADERCHECK_IMAGE_MODULE to its path)";
}

}  // namespace

const ImageModuleApi* image_module(std::string& error) {
  ModuleState& s = state();
  std::call_once(s.once, [&] { load(s); });
  if (!s.api) error = s.error;
  return s.api;
}

bool image_module_loaded() { return state().api != nullptr; }

}  // namespace sc
