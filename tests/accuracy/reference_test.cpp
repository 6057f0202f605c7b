#include <gtest/gtest.h>

#include <cmath>

#include "accuracy/golden_check.h"
#include "accuracy/reference_model.h"
#include "accuracy/reference_render.h"
#include "cases/case_loader.h"

namespace sc {
namespace {

CaseSpec shipped(const std::string& rel) {
  CaseLoad load = load_case_file(std::string(SC_SOURCE_DIR) + "/cases/" + rel);
  EXPECT_TRUE(load.spec.has_value());
  return load.spec ? *load.spec : CaseSpec{};
}

TEST(ReferenceModel, ChosenByShaderFileNames) {
  std::string why;
  ShaderPaths p;
  p.vertex = "x/specular.vert", p.fragment = "x/specular.frag";
  EXPECT_EQ(lighting_model_of(p, why), LightingModel::specular);
  p.vertex = "x/lamp.vert";
  EXPECT_FALSE(lighting_model_of(p, why).has_value()) << "a lit model needs the world-space vertex shader";
  p.fragment = "x/student.frag";
  EXPECT_FALSE(lighting_model_of(p, why).has_value());
  EXPECT_NE(why.find("student.frag"), std::string::npos);
}

TEST(ReferenceRender, CentreOfTheFrontFaceIsAnalytic) {
  CaseSpec spec = shipped("basic_lighting/basic-lit-faces.yaml");
  spec.camera.position = {0, 0, 3};
  spec.width = spec.height = 33;
  ReferenceImage ref = render_reference(spec);
  ASSERT_TRUE(ref.ok) << ref.error;
  // The centre ray hits (0, 0, 0.5) on the +z face; light at (1.2, 1, 2).
  double lx = 1.2, ly = 1.0, lz = 1.5, l = std::sqrt(lx * lx + ly * ly + lz * lz);
  double diff = lz / l;
  const double* px = &ref.rgba[(16 * 33 + 16) * 4];
  EXPECT_NEAR(px[0], (0.1 + diff) * 1.0, 1e-12);
  EXPECT_NEAR(px[1], (0.1 + diff) * 0.5, 1e-12);
  EXPECT_NEAR(px[3], 1.0, 0);
  EXPECT_EQ(ref.surface[16 * 33 + 16], 5);   // object 0, face +z
  EXPECT_EQ(ref.surface[0], -1);             // background in the corner
}

TEST(GoldenCheck, InteriorIsStrictEdgesAreBounded) {
  CaseSpec spec = shipped("lighting_scene/lighting-scene.yaml");
  ReferenceImage ref = render_reference(spec);
  ASSERT_TRUE(ref.ok) << ref.error;
  Image golden = reference_as_image(ref);
  EXPECT_EQ(check_golden(ref, golden, true).outcome, GoldenCheck::Outcome::pass);

  // One interior pixel off by one 8-bit step fails.
  int ix = -1, iy = -1, ex = -1, ey = -1;
  for (int y = 1; y < ref.height - 1; ++y)
    for (int x = 1; x < ref.width - 1; ++x) {
      bool edge = near_surface_change(ref, x, y, 1);
      int s = ref.surface[y * ref.width + x];
      if (!edge && s >= 0 && ix < 0) ix = x, iy = y;
      if (edge && ex < 0) ex = x, ey = y;
    }
  ASSERT_GE(ix, 0);
  ASSERT_GE(ex, 0);
  Image bad = golden;
  bad.at(ix, iy, 0) += 1.0f / 255.0f;
  GoldenCheck c = check_golden(ref, bad, true);
  EXPECT_EQ(c.outcome, GoldenCheck::Outcome::fail);
  EXPECT_EQ(c.interior_failing, 1);

  // An edge pixel may differ completely, within the edge budget.
  Image edge = golden;
  edge.at(ex, ey, 0) = 1.0f - edge.at(ex, ey, 0);
  c = check_golden(ref, edge, true);
  EXPECT_EQ(c.outcome, GoldenCheck::Outcome::pass) << c.message;
  EXPECT_EQ(c.edge_differing, 1);

  Image small(8, 8);
  EXPECT_EQ(check_golden(ref, small, true).outcome, GoldenCheck::Outcome::error);
}

}  // namespace
}  // namespace sc
