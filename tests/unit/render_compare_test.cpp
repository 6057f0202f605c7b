// The comparator on real OSMesa renders of the shipped cases: jitter passes, real
// shading errors fail.
// specular and materials cases, plus image I/O round trips.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cases/case_loader.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "render/uniform_binder.h"
#include "test_util.h"
#include "compare_util.h"

namespace fs = std::filesystem;
using namespace sc;
using sc_test::dump;
using sc_test::TempDir;
using namespace sc_test;

namespace {

// ---------------------------------------------------------------- real renders

Renderer* renderer() {
  static std::unique_ptr<Renderer> r;
  static std::string error;
  if (!r && error.empty()) {
    r = make_renderer(RendererConfig{}, error);
    if (!r && error.empty()) error = "unknown error";
  }
  return r.get();
}

std::string case_path(const std::string& rel) { return std::string(SC_SOURCE_DIR) + "/cases/" + rel; }

CaseSpec load_shipped(const std::string& rel) {
  CaseLoad l = load_case_file(case_path(rel));
  EXPECT_TRUE(l.spec.has_value()) << dump(l.diagnostics);
  return l.spec ? *l.spec : CaseSpec{};
}

UniformValue& uniform(CaseSpec& c, const std::string& name) {
  for (auto& u : c.objects[0].uniforms)
    if (u.name == name) return u;
  ADD_FAILURE() << "the case has no uniform " << name;
  static UniformValue none;
  return none;
}

// Builds, binds and draws every object of the case as the runner would.
Image render_case(const CaseSpec& c) {
  Renderer* r = renderer();
  if (!r) {
    ADD_FAILURE() << "no OSMesa renderer";
    return Image();
  }
  FrameSpec frame;
  frame.width = c.width;
  frame.height = c.height;
  for (int i = 0; i < 4; ++i) frame.clear[i] = static_cast<float>(c.clear[i]);
  for (const ObjectSpec& o : c.objects) {
    ProgramBuild b = r->build({o.shaders.vertex, sc_test::read_all(o.shaders.vertex)},
                              {o.shaders.fragment, sc_test::read_all(o.shaders.fragment)});
    if (b.status != ProgramBuild::Status::ok) {
      ADD_FAILURE() << "build failed:\n" << dump(b.diagnostics);
      return Image();
    }
    BuiltinUniforms bi;
    bi.model = model_matrix(o.model);
    bi.view = view_matrix(c.camera);
    bi.projection = projection_matrix(c.camera, c.width, c.height);
    bi.view_pos = c.camera.position;
    Binding bind = bind_uniforms(b.uniforms, o.uniforms, bi, c.file, o.shaders.fragment);
    EXPECT_FALSE(has_errors(bind.diagnostics)) << dump(bind.diagnostics);
    frame.draws.push_back(Draw{b.id, bind.settings, {}});
  }
  RenderOutput out = r->render(frame);
  EXPECT_TRUE(out.ok) << out.error;
  return out.image;
}

class RenderCompare : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!renderer()) GTEST_SKIP() << "OSMesa cannot create a GL 3.3 core context here";
  }
};

// The camera and its target moved sideways by a fraction of a pixel (at the target's distance).
void jitter(CaseSpec& c, double px_x, double px_y) {
  double dist = 0;
  for (int i = 0; i < 3; ++i) dist += (c.camera.position[i] - c.camera.target[i]) * (c.camera.position[i] - c.camera.target[i]);
  dist = std::sqrt(dist);
  double pixel = 2 * dist * std::tan(c.camera.fov * M_PI / 360.0) / c.height;
  // Screen right and up for a camera looking down -z (the specular case) are +x and +y.
  c.camera.position[0] += px_x * pixel;
  c.camera.target[0] += px_x * pixel;
  c.camera.position[1] += px_y * pixel;
  c.camera.target[1] += px_y * pixel;
}

TEST_F(RenderCompare, ShippedCaseMatchesItsShippedGolden) {
  CaseSpec c = load_shipped("specular/specular-highlight.yaml");
  Image render = render_case(c);
  Image golden;
  std::string err;
  ASSERT_TRUE(read_image(c.golden, golden, err)) << err;
  Comparison cm = compare_images(render, golden, c.tolerance, true);
  EXPECT_EQ(cm.outcome, CompareOutcome::pass) << describe(cm);
  std::printf("  %s\n", describe(cm).c_str());
}

TEST_F(RenderCompare, RenderIsDeterministicAndNotBlank) {
  CaseSpec c = load_shipped("specular/specular-highlight.yaml");
  Image a = render_case(c), b = render_case(c);
  ASSERT_EQ(a.width, 256);
  EXPECT_FALSE(is_constant(a));
  EXPECT_TRUE(same_bits(a, b));
  Comparison cm = compare_images(a, quantize_8bit(a), Tolerance{}, true);
  EXPECT_EQ(cm.outcome, CompareOutcome::pass) << describe(cm);
  EXPECT_TRUE(cm.exact);
}

TEST_F(RenderCompare, SubPixelCameraJitterPasses) {
  for (const char* rel : {"specular/specular-highlight.yaml", "materials/materials-default.yaml"}) {
    CaseSpec c = load_shipped(rel);
    Image golden = quantize_8bit(render_case(c));
    const double shifts[][2] = {{0.3, 0}, {0, 0.4}, {-0.25, 0.35}, {0.45, -0.45}};
    for (const auto& s : shifts) {
      SCOPED_TRACE(std::string(rel) + " jitter " + std::to_string(s[0]) + ", " + std::to_string(s[1]) + " px");
      CaseSpec j = c;
      jitter(j, s[0], s[1]);
      Image r = render_case(j);
      Comparison cm = compare_images(r, golden, Tolerance{}, true);
      EXPECT_FALSE(cm.exact) << "the jitter changed nothing: the test would prove nothing";
      EXPECT_GT(cm.metrics.differing_pixels, 0) << describe(cm);
      EXPECT_EQ(cm.outcome, CompareOutcome::pass) << describe(cm);
      std::printf("  %s jitter (%.2f, %.2f) px: %s\n", rel, s[0], s[1], describe(cm).c_str());
    }
  }
}

TEST_F(RenderCompare, ThreePercentBrightnessErrorFails) {
  CaseSpec c = load_shipped("specular/specular-highlight.yaml");
  Image golden = quantize_8bit(render_case(c));
  // The whole result scales with lightColor: a 3 % brighter light is a 3 % brighter image.
  uniform(c, "lightColor").values = {1.03, 1.03, 1.03};
  Comparison cm = compare_images(render_case(c), golden, Tolerance{}, true);
  EXPECT_EQ(cm.outcome, CompareOutcome::fail) << describe(cm);
  EXPECT_GT(cm.metrics.failing_pixels, 1000) << describe(cm);
  std::printf("  %s\n", describe(cm).c_str());
}

TEST_F(RenderCompare, MovedHighlightFails) {
  CaseSpec c = load_shipped("specular/specular-highlight.yaml");
  Image golden = quantize_8bit(render_case(c));
  UniformValue& light = uniform(c, "lightPos");
  ASSERT_EQ(light.values.size(), 3u);
  light.values[0] += 0.1;  // (0.6, 0.6, 2) -> (0.7, 0.6, 2)
  Comparison cm = compare_images(render_case(c), golden, Tolerance{}, true);
  EXPECT_EQ(cm.outcome, CompareOutcome::fail) << describe(cm);
  EXPECT_GT(cm.metrics.failing_pixels, cm.metrics.allowed_failing * 10) << describe(cm);
  std::printf("  %s\n", describe(cm).c_str());
}

TEST_F(RenderCompare, ShininessThirtyTwoToThirtySixFails) {
  CaseSpec c = load_shipped("materials/materials-default.yaml");
  Image golden = quantize_8bit(render_case(c));
  UniformValue& sh = uniform(c, "material.shininess");
  ASSERT_EQ(sh.values, (std::vector<double>{32}));
  sh.values = {36};
  Comparison cm = compare_images(render_case(c), golden, Tolerance{}, true);
  EXPECT_EQ(cm.outcome, CompareOutcome::fail) << describe(cm);
  EXPECT_GT(cm.metrics.failing_pixels, cm.metrics.allowed_failing * 10) << describe(cm);
  std::printf("  %s\n", describe(cm).c_str());
}

TEST_F(RenderCompare, BlankRenderFails) {
  CaseSpec c = load_shipped("specular/specular-highlight.yaml");
  Image golden = quantize_8bit(render_case(c));
  uniform(c, "objectColor").values = {0, 0, 0};  // a black cube on the black clear colour
  Image r = render_case(c);
  ASSERT_TRUE(is_constant(r));
  Comparison cm = compare_images(r, golden, Tolerance{}, true);
  EXPECT_EQ(cm.outcome, CompareOutcome::fail) << describe(cm);
  EXPECT_NE(cm.message.find("blank"), std::string::npos) << cm.message;
}

TEST_F(RenderCompare, NaNPixelsOfARealRenderAreNonfinite) {
  CaseSpec c = load_shipped("specular/specular-highlight.yaml");
  Image golden = quantize_8bit(render_case(c));
  Image r = render_case(c);
  r.at(128, 128, 0) = kNaN;
  r.at(10, 10, 1) = kNaN;  // background
  Comparison cm = compare_images(r, golden, Tolerance{}, true);
  EXPECT_EQ(cm.outcome, CompareOutcome::nonfinite) << describe(cm);
  EXPECT_EQ(cm.metrics.nonfinite_pixels, 2);
  EXPECT_EQ(cm.metrics.first_nonfinite_x, 10);
  EXPECT_EQ(cm.metrics.first_nonfinite_y, 10);
}

}  // namespace
