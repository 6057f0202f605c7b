// Run-time loading of the GL context libraries (libOSMesa.so.8, libEGL.so.1).
// Nothing in shadercheck links a GL library at build time: the OSMesa and EGL
// backends dlopen theirs on first use, so one binary runs on a machine that has
// only one of them (Debian sid has no OSMesa), and `shadercheck lint` without
// --mesa never loads GL at all.
#pragma once
#include <string>

namespace sc {

// The context libraries, and the Debian packages that install them.
constexpr const char* kOsmesaSoname = "libOSMesa.so.8";
constexpr const char* kOsmesaInstall = "install libosmesa6";
constexpr const char* kEglSoname = "libEGL.so.1";  // glvnd; Mesa's EGL is the vendor library libegl-mesa0
constexpr const char* kEglInstall = "install libegl1 libegl-mesa0";
// glvnd loads it on the first EGL call (its egl_vendor.d entry names it so); from
// Mesa 24 on it links the whole Gallium driver, LLVM included.
constexpr const char* kMesaEglVendorSoname = "libEGL_mesa.so.0";

// A library loaded once per process and never unloaded: Mesa leaves threads and
// atexit handlers behind that must not outlive their code.
class GlLibrary {
 public:
  // Loads `soname` (or returns the copy already loaded). Null with `error` set to
  // the loader's reason and `install_hint` ("install libosmesa6") when it cannot.
  static const GlLibrary* open(const char* soname, const char* install_hint, std::string& error);

  // The exported symbol, or null. Only for the library's own entry points
  // (OSMesa*, egl*): GL functions come from the context's GetProcAddress.
  void* symbol(const char* name) const;
  const std::string& soname() const { return soname_; }

  // True once exit() has begun tearing down the libraries loaded here. A context
  // destroyed after that (one held in a static) must not call into them: their
  // own static destructors (LLVM's, Mesa's) were registered after the holder's
  // and so have already run. Contexts skip their teardown then; the process is
  // going anyway.
  static bool exiting();

  // Looks up `name` and stores it in `fn` cast to its type; on failure records the
  // name in `missing` (the first one) and returns false.
  template <typename F>
  bool bind(F& fn, const char* name, std::string& missing) const {
    fn = reinterpret_cast<F>(symbol(name));
    if (!fn && missing.empty()) missing = name;
    return fn != nullptr;
  }

 private:
  GlLibrary(std::string soname, void* handle) : soname_(std::move(soname)), handle_(handle) {}
  std::string soname_;
  void* handle_ = nullptr;
};

}  // namespace sc
