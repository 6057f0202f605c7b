// Each GL backend through the real libraries: the context it makes, the float
// target, recycling, errors, and that OSMesa and EGL draw the same bits. A
// backend whose library is not installed is skipped with the loader's reason.
#include <GL/glcorearb.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cases/case_loader.h"
#include "render/gl_context.h"
#include "render/gl_library.h"
#include "render/renderer.h"
#include "run/case_result.h"
#include "run/draw_case.h"
#include "test_util.h"

namespace fs = std::filesystem;
using namespace sc;


namespace {

RendererConfig config_of(const std::string& name) {
  RendererConfig c;
  std::string error;
  if (!parse_renderer_spec(name, c, error)) ADD_FAILURE() << error;
  return c;
}

// A renderer of backend `name`, or null with `skip` set when the backend is not
// there on this machine (not built, or its library not installed). Any other
// failure is a test failure: the library is there but does not work.
std::unique_ptr<Renderer> make(const std::string& name, std::string& skip) {
  RendererConfig c = config_of(name);
  if ((c.backend == "osmesa" && !built_with("osmesa")) || (c.backend == "egl" && !built_with("egl"))) {
    skip = "this build has no " + name + " backend";
    return nullptr;
  }
  std::string error;
  std::unique_ptr<Renderer> r = make_renderer(c, error);
  if (!r && error.find("cannot load") != std::string::npos) skip = error;
  else if (!r) ADD_FAILURE() << name << ": " << error;
  return r;
}

const char* kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec3 aPos;\n"
    "void main() { gl_Position = vec4(aPos.xy, 0.0, 1.0); }\n";

// Values a clamped or 8-bit target could not hold.
const char* kFragment =
    "#version 330 core\n"
    "out vec4 FragColor;\n"
    "void main() { FragColor = vec4(2.5, -1.0, 0.125, 1.0); }\n";

Image draw_flat(Renderer& r, int size = 32) {
  ProgramBuild b = r.build({"t.vert", kVertex}, {"t.frag", kFragment});
  EXPECT_EQ(b.status, ProgramBuild::Status::ok) << sc_test::dump(b.diagnostics);
  FrameSpec f;
  f.width = f.height = size;
  f.clear = {0.25f, 0.5f, 0.75f, 1.0f};
  f.draws.push_back(Draw{b.id, {}, {}});
  RenderOutput out = r.render(f);
  EXPECT_TRUE(out.ok) << out.error;
  return out.image;
}

bool same_bits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         a.pixels.size() == b.pixels.size() &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

class Backends : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    r_ = make(GetParam(), skip_);
    if (!r_ && !skip_.empty()) GTEST_SKIP() << skip_;
    ASSERT_TRUE(r_);
  }
  std::unique_ptr<Renderer> r_;
  std::string skip_;
};

}  // namespace

TEST_P(Backends, ReportsItsBackendAndACoreContext) {
  RendererFacts f = r_->facts();
  EXPECT_EQ(f.backend, GetParam());
  EXPECT_GE(f.gl_major * 10 + f.gl_minor, 33);
  EXPECT_EQ(f.fingerprint, r_->describe());
  EXPECT_NE(f.fingerprint.find("; "), std::string::npos) << f.fingerprint;
  EXPECT_FALSE(f.extensions.empty());
}

TEST_P(Backends, FloatTargetKeepsWhatTheShaderWrote) {
  Image img = draw_flat(*r_);
  ASSERT_EQ(img.width, 32);
  const float* centre = &img.pixels[(16 * 32 + 16) * 4];
  EXPECT_EQ(centre[0], 2.5f);
  EXPECT_EQ(centre[1], -1.0f);
  EXPECT_EQ(centre[2], 0.125f);
  EXPECT_EQ(centre[3], 1.0f);
  // The cube's front face spans [-0.5, 0.5]: the corner keeps the clear colour.
  EXPECT_EQ(img.pixels[0], 0.25f);
  EXPECT_EQ(img.pixels[1], 0.5f);
  EXPECT_EQ(img.pixels[2], 0.75f);
}

TEST_P(Backends, ARendererMadeAgainDrawsTheSame) {
  Image first = draw_flat(*r_);
  r_.reset();  // as grade recycles a worker's renderer: the context (and an EGL display) goes
  r_ = make(GetParam(), skip_);
  ASSERT_TRUE(r_);
  EXPECT_TRUE(same_bits(first, draw_flat(*r_)));
}

TEST_P(Backends, AnotherFrameSizeGetsItsOwnTarget) {
  Image small = draw_flat(*r_, 16);
  Image big = draw_flat(*r_, 64);
  EXPECT_EQ(small.width, 16);
  EXPECT_EQ(big.width, 64);
  EXPECT_EQ(big.pixels[(32 * 64 + 32) * 4], 2.5f);
}

INSTANTIATE_TEST_SUITE_P(Render, Backends, ::testing::Values("osmesa", "egl"),
                         [](const auto& info) { return info.param; });

// Goldens blessed through OSMesa must hold through EGL: on one Mesa both reach
// the same llvmpipe, so every shipped case must come out bit for bit the same
// (in float, before any quantisation). Both renderers live in one process and
// alternate; that each really draws in its own context is the next test's.
TEST(RenderBackends, OsmesaAndEglDrawTheSameBitsOnEveryShippedCase) {
  std::string skip;
  std::unique_ptr<Renderer> osmesa = make("osmesa", skip);
  if (!osmesa) GTEST_SKIP() << skip;
  std::unique_ptr<Renderer> egl = make("egl", skip);
  if (!egl) GTEST_SKIP() << skip;
  EXPECT_EQ(osmesa->describe(), egl->describe()) << "alternate goldens are keyed by this fingerprint";
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(SC_SOURCE_DIR) + "/cases")) {
    if (e.path().extension() != ".yaml") continue;
    CaseLoad l = load_case_file(e.path().string());
    ASSERT_TRUE(l.spec) << e.path() << sc_test::dump(l.diagnostics);
    Image a, b;
    CaseResult ra, rb;
    ASSERT_TRUE(draw_case(*osmesa, *l.spec, MainSources{}, a, ra)) << e.path() << ": " << ra.message;
    ASSERT_TRUE(draw_case(*egl, *l.spec, MainSources{}, b, rb)) << e.path() << ": " << rb.message;
    EXPECT_TRUE(same_bits(a, b)) << e.path() << ": OSMesa and EGL renders differ";
    ++n;
  }
  EXPECT_GE(n, 12);
}

// A context's own state, read through its own function pointers.
struct ContextProbe {
  std::unique_ptr<GlContext> ctx;
  PFNGLCLEARCOLORPROC clear_color = nullptr;
  PFNGLGETFLOATVPROC get_floatv = nullptr;

  explicit ContextProbe(const std::string& spec) {
    std::string error;
    ctx = open_gl_context(config_of(spec), error);
    if (!ctx) return;
    clear_color = reinterpret_cast<PFNGLCLEARCOLORPROC>(ctx->proc("glClearColor"));
    get_floatv = reinterpret_cast<PFNGLGETFLOATVPROC>(ctx->proc("glGetFloatv"));
  }
  void set(float red) {
    std::string error;
    ASSERT_TRUE(ctx->make_current(error)) << error;
    clear_color(red, 0, 0, 1);
  }
  float get() {
    std::string error;
    EXPECT_TRUE(ctx->make_current(error)) << error;
    float v[4] = {-1, -1, -1, -1};
    get_floatv(GL_COLOR_CLEAR_VALUE, v);
    return v[0];
  }
};

// OSMesa and Mesa's EGL share one GL dispatch, and glvnd skips eglMakeCurrent for
// the context it thinks current: unless a switch releases the other backend's
// context first, one context's calls land in the other (this failed before).
// Each context keeps its own clear colour through switches and destructions.
// Sets a clear colour per context, reads them back through switches, destroys
// the first and reads the others again.
void expect_own_state(const std::vector<std::string>& specs) {
  std::vector<std::unique_ptr<ContextProbe>> probes;
  for (const auto& s : specs) {
    probes.push_back(std::make_unique<ContextProbe>(s));
    if (!probes.back()->ctx) GTEST_SKIP() << s << " does not work here";
  }
  for (size_t i = 0; i < probes.size(); ++i) probes[i]->set(0.25f * (i + 1));
  for (int round = 0; round < 2; ++round)
    for (size_t i = 0; i < probes.size(); ++i)
      EXPECT_EQ(probes[i]->get(), 0.25f * (i + 1)) << probes[i]->ctx->describe() << ", round " << round;
  // The first one goes (made current to be torn down); the others still get their own calls.
  probes.erase(probes.begin());
  for (size_t i = 0; i < probes.size(); ++i)
    EXPECT_EQ(probes[i]->get(), 0.25f * (i + 2)) << probes[i]->ctx->describe() << " after a destruction";
}

TEST(RenderBackends, EachContextGetsItsOwnCallsWhenSeveralAreAlive) {
  if (!built_with("osmesa") || !built_with("egl")) GTEST_SKIP() << "needs a build with both backends";
  expect_own_state({"osmesa", "egl"});           // the case that failed: one of each
  expect_own_state({"egl", "osmesa"});
  expect_own_state({"osmesa", "egl", "egl"});    // two on one EGL display
}

// A renderer held in a static outlives the libraries' own static destructors
// (LLVM's, Mesa's: registered when dlopen loaded them, after the holder's), so
// at exit its context must not call into them. This crashed (SIGSEGV after the
// last test) before contexts skipped their teardown during exit. The child is
// this binary run again (a fresh process: this one has had GL contexts, whose
// threads and locks a plain fork would not carry over) with only the helper
// test below selected.
TEST(RenderBackends, ARendererInAStaticDoesNotCrashTheExit) {
  for (const char* name : {"osmesa", "egl"}) {
    if (std::string(name) == "osmesa" ? !built_with("osmesa") : !built_with("egl")) continue;
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::setenv("SC_STATIC_RENDERER_CHILD", name, 1);
      ::execl("/proc/self/exe", "unit_render_backend_test", "--gtest_filter=RenderBackends.StaticRendererChild",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 4) continue;  // library not installed here
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << name << ": the child " << (WIFSIGNALED(status) ? "died of signal " : "exited ")
        << (WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
  }
}

// The child's half (does nothing unless the test above started it).
TEST(RenderBackends, StaticRendererChild) {
  const char* name = std::getenv("SC_STATIC_RENDERER_CHILD");
  if (!name) GTEST_SKIP() << "run by ARendererInAStaticDoesNotCrashTheExit";
  static std::unique_ptr<Renderer> held;
  std::string error;
  held = make_renderer(config_of(name), error);
  if (!held) ::_exit(error.find("cannot load") != std::string::npos ? 4 : 3);
  // A shipped case drawn, as in a real run (compiled and JIT-compiled programs).
  CaseLoad l = load_case_file(std::string(SC_SOURCE_DIR) + "/cases/specular/specular-highlight.yaml");
  Image img;
  CaseResult r;
  if (!l.spec || !draw_case(*held, *l.spec, MainSources{}, img, r)) ::_exit(5);
  std::exit(0);      // every static destructor runs, the libraries' included
}

TEST(RenderBackends, AutomaticFollowsTheEnvironment) {
  if (!built_with("osmesa") || !built_with("egl")) GTEST_SKIP() << "needs a build with both backends";
  const char* old = std::getenv("SHADERCHECK_RENDERER");
  std::string saved = old ? old : "";
  for (const char* want : {"egl", "osmesa"}) {
    ::setenv("SHADERCHECK_RENDERER", want, 1);
    std::string error;
    std::unique_ptr<Renderer> r = make_renderer(RendererConfig{}, error);
    if (!r && error.find("cannot load") != std::string::npos) continue;
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->facts().backend, want);
  }
  ::setenv("SHADERCHECK_RENDERER", "nonsense", 1);
  std::string error;
  EXPECT_FALSE(make_renderer(RendererConfig{}, error));
  EXPECT_NE(error.find("SHADERCHECK_RENDERER"), std::string::npos) << error;
  if (old) ::setenv("SHADERCHECK_RENDERER", saved.c_str(), 1);
  else ::unsetenv("SHADERCHECK_RENDERER");
}

TEST(RenderBackends, AMissingLibraryNamesWhatToInstall) {
  std::string error;
  EXPECT_EQ(GlLibrary::open("libshadercheck-no-such-gl.so.1", "install libfoo1", error), nullptr);
  EXPECT_NE(error.find("cannot load libshadercheck-no-such-gl.so.1 (install libfoo1)"), std::string::npos) << error;
}

TEST(RenderBackends, AnEglDeviceThatDoesNotExistIsAnError) {
  if (!built_with("egl")) GTEST_SKIP() << "this build has no EGL backend";
  std::vector<EglDevice> devices;
  std::string error;
  if (!list_egl_devices(devices, error)) GTEST_SKIP() << error;
  RendererConfig c = config_of("egl:device " + std::to_string(devices.size()));
  std::unique_ptr<Renderer> r = make_renderer(c, error);
  EXPECT_FALSE(r);
  EXPECT_NE(error.find("EGL device"), std::string::npos) << error;
}

// An EGL device (EGL_EXT_platform_device) draws too: on a machine without a GPU
// Mesa still lists its software device, which must give llvmpipe's bits.
TEST(RenderBackends, EveryEglDeviceDraws) {
  if (!built_with("egl")) GTEST_SKIP() << "this build has no EGL backend";
  std::vector<EglDevice> devices;
  std::string error;
  if (!list_egl_devices(devices, error)) GTEST_SKIP() << error;
  if (devices.empty()) GTEST_SKIP() << "no EGL device";
  for (const EglDevice& d : devices) {
    std::string skip;
    std::unique_ptr<Renderer> r = make("egl:device " + std::to_string(d.index), skip);
    ASSERT_TRUE(r) << "device " << d.index << ": " << skip;
    EXPECT_EQ(r->facts().backend, "egl");
    Image img = draw_flat(*r);
    EXPECT_EQ(img.pixels[(16 * 32 + 16) * 4], 2.5f) << r->describe();
  }
}
