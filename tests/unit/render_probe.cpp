// render_probe: what GL this machine offers, for the e2e renderer tests (and for
// a person choosing `--renderer egl:device N`). Small on purpose (render, cases
// and binding layers only: no lint, no image library), so it also builds where
// the rest does not yet, e.g. in a newer Debian's chroot.
//
//   render_probe
//     backend osmesa ok: osmesa (libOSMesa.so.8) | llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6
//     backend egl failed: cannot load libEGL.so.1 (install libegl1 libegl-mesa0): ...
//     device 0 software:
//     device 1 gpu: NVIDIA ... /dev/dri/renderD128
//   render_probe --renderer SPEC CASE.yaml...
//     one line per case: its name and the digest of its RGBA32F render's bits
//   render_probe --first-context SPEC N
//     a worker's first context as the engine's workers make it: N forked children
//     each make a renderer, first with nothing loaded in the parent, then after
//     preload_gl_libraries() (what the engine does); medians of wall and CPU ms
//
// Exit status 0 when at least one backend works (or every case rendered), 1 otherwise.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cases/case_loader.h"
#include "core/digest.h"
#include "render/gl_context.h"
#include "render/gl_renderer.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "render/uniform_binder.h"

using namespace sc;

namespace {

std::string read_file(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  std::string s;
  if (!f) return s;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  std::fclose(f);
  return s;
}

// Draws every object of the case as the runner does (run/draw_case.cpp).
bool render_case(Renderer& r, const CaseSpec& c, Image& out, std::string& error) {
  FrameSpec frame;
  frame.width = c.width;
  frame.height = c.height;
  for (int i = 0; i < 4; ++i) frame.clear[i] = static_cast<float>(c.clear[i]);
  for (const ObjectSpec& o : c.objects) {
    ProgramBuild b = r.build({o.shaders.vertex, read_file(o.shaders.vertex)},
                             {o.shaders.fragment, read_file(o.shaders.fragment)});
    if (b.status != ProgramBuild::Status::ok) {
      error = "does not build" + (b.diagnostics.empty() ? "" : ": " + format(b.diagnostics[0]));
      return false;
    }
    BuiltinUniforms bi;
    bi.model = model_matrix(o.model);
    bi.view = view_matrix(c.camera);
    bi.projection = projection_matrix(c.camera, c.width, c.height);
    bi.view_pos = c.camera.position;
    Binding bind = bind_uniforms(b.uniforms, o.uniforms, bi, c.file, o.shaders.fragment);
    frame.draws.push_back(Draw{b.id, bind.settings, {}});  // the probe draws no textures
  }
  RenderOutput ro = r.render(frame);
  if (!ro.ok) {
    error = ro.error;
    return false;
  }
  out = std::move(ro.image);
  return true;
}

int digests(const std::string& spec, const std::vector<std::string>& files) {
  RendererConfig c;
  std::string error;
  if (!parse_renderer_spec(spec, c, error)) {
    std::cerr << "render_probe: " << error << "\n";
    return 2;
  }
  std::unique_ptr<Renderer> r = make_renderer(c, error);
  if (!r) {
    std::cerr << "render_probe: " << error << "\n";
    return 1;
  }
  std::cout << "# " << r->facts().backend << ": " << r->describe() << "\n";
  int bad = 0;
  for (const std::string& f : files) {
    CaseLoad l = load_case_file(f);
    Image img;
    if (!l.spec) {
      std::cout << f << " does not load\n";
      ++bad;
    } else if (!render_case(*r, *l.spec, img, error)) {
      std::cout << l.spec->name << " " << error << "\n";
      ++bad;
    } else {
      std::cout << l.spec->name << " " << digest_of(img.pixels.data(), img.pixels.size() * sizeof(float)).hex()
                << "\n";
    }
  }
  return bad ? 1 : 0;
}

double cpu_ms() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

// N children, each timing make_renderer right after the fork; medians of {wall, CPU}.
bool time_children(const RendererConfig& c, int n, double& wall, double& cpu) {
  std::vector<double> w, u;
  for (int i = 0; i < n; ++i) {
    int fd[2];
    if (::pipe(fd) != 0) return false;
    pid_t pid = ::fork();
    if (pid == 0) {
      double c0 = cpu_ms();
      auto t0 = std::chrono::steady_clock::now();
      std::string error;
      bool ok = make_renderer(c, error) != nullptr;
      double v[2] = {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
                     cpu_ms() - c0};
      if (!ok) v[0] = -1;
      ssize_t ignored = ::write(fd[1], v, sizeof v);
      (void)ignored;
      ::_exit(ok ? 0 : 1);
    }
    double v[2] = {-1, -1};
    ssize_t got = ::read(fd[0], v, sizeof v);
    ::waitpid(pid, nullptr, 0);
    ::close(fd[0]);
    ::close(fd[1]);
    if (got != sizeof v || v[0] < 0) return false;
    w.push_back(v[0]);
    u.push_back(v[1]);
  }
  std::sort(w.begin(), w.end());
  std::sort(u.begin(), u.end());
  wall = w[w.size() / 2];
  cpu = u[u.size() / 2];
  return true;
}

int first_context(const std::string& spec, int n) {
  RendererConfig c;
  std::string error;
  if (!parse_renderer_spec(spec, c, error) || n < 1) {
    std::cerr << "render_probe: " << (n < 1 ? "N must be at least 1" : error) << "\n";
    return 2;
  }
  double w0, c0, w1, c1;
  if (!time_children(c, n, w0, c0)) {
    std::cerr << "render_probe: " << spec << ": no renderer in a forked child\n";
    return 1;
  }
  preload_gl_libraries();
  if (!time_children(c, n, w1, c1)) return 1;
  std::printf("%s first context in a forked worker, median of %d (ms): nothing preloaded wall %.1f CPU %.1f; "
              "libraries preloaded wall %.1f CPU %.1f\n", spec.c_str(), n, w0, c0, w1, c1);
  return 0;
}

int list() {
  int working = 0;
  for (const char* name : {"osmesa", "egl"}) {
    RendererConfig c;
    std::string error;
    parse_renderer_spec(name, c, error);
    std::unique_ptr<GlContext> ctx = open_gl_context(c, error);
    std::string where = ctx ? ctx->describe() : "";
    std::unique_ptr<Renderer> r = ctx ? make_gl_renderer(std::move(ctx), error) : nullptr;
    if (r) {
      ++working;
      std::cout << "backend " << name << " ok: " << where << " | " << r->describe() << "\n";
    } else {
      std::cout << "backend " << name << " failed: " << error << "\n";
    }
  }
  std::vector<EglDevice> devices;
  std::string error;
  if (!list_egl_devices(devices, error)) std::cout << "devices: " << error << "\n";
  for (const EglDevice& d : devices) {
    std::cout << "device " << d.index << (d.software ? " software:" : " gpu:");
    if (!d.name.empty()) std::cout << " " << d.name;
    if (!d.drm_node.empty()) std::cout << " " << d.drm_node;
    std::cout << "\n";
  }
  return working > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 1) return list();
  if (argc >= 3 && std::strcmp(argv[1], "--renderer") == 0) return digests(argv[2], {argv + 3, argv + argc});
  if (argc == 4 && std::strcmp(argv[1], "--first-context") == 0) return first_context(argv[2], std::atoi(argv[3]));
  std::cerr << "usage: render_probe [--renderer SPEC CASE.yaml... | --first-context SPEC N]\n";
  return 2;
}
