// The other views explain draws a passing edit in (explain/other_views.h): the camera
// and the lights moved, the camera's own viewPos and the colours left alone, and the
// highlight view's light mirrored about the face the camera sees most.
#include <gtest/gtest.h>

#include <cmath>

#include "explain/other_views.h"

namespace sc {
namespace {

UniformValue vec3_uniform(const std::string& name, double x, double y, double z) {
  UniformValue u;
  u.name = name;
  u.values = {x, y, z};
  u.outer = 3;
  return u;
}

CaseSpec lab_case() {
  CaseSpec spec;
  spec.camera.position = {0.5, 0.3, 3.0};
  ObjectSpec o;
  o.uniforms = {vec3_uniform("lightPos", 1.2, 1.0, 2.0), vec3_uniform("light.position", 1.2, 1.0, 2.0),
                vec3_uniform("viewPos", 0.5, 0.3, 3.0), vec3_uniform("objectColor", 1.0, 0.5, 0.31)};
  spec.objects.push_back(o);
  return spec;
}

double length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

TEST(OtherViews, TurnsTheCameraAndTheLightsNotTheColoursOrViewPos) {
  const CaseSpec spec = lab_case();
  const CaseSpec seen = other_view(spec, {90.0, -90.0});
  // The camera 90 degrees about its up axis (y) through the target: (x, z) -> (z, -x), as far away.
  EXPECT_NEAR(seen.camera.position[0], 3.0, 1e-9);
  EXPECT_NEAR(seen.camera.position[1], 0.3, 1e-9);
  EXPECT_NEAR(seen.camera.position[2], -0.5, 1e-9);
  EXPECT_NEAR(length(seen.camera.position), length(spec.camera.position), 1e-9);
  // Both spellings of the light's position turned -90 degrees about y: (x, z) -> (-z, x).
  for (size_t k : {0u, 1u}) {
    const std::vector<double>& v = seen.objects[0].uniforms[k].values;
    EXPECT_NEAR(v[0], -2.0, 1e-9) << seen.objects[0].uniforms[k].name;
    EXPECT_NEAR(v[1], 1.0, 1e-9);
    EXPECT_NEAR(v[2], 1.2, 1e-9);
  }
  EXPECT_EQ(seen.objects[0].uniforms[2].values, spec.objects[0].uniforms[2].values);  // viewPos: the camera's
  EXPECT_EQ(seen.objects[0].uniforms[3].values, spec.objects[0].uniforms[3].values);  // a colour
}

TEST(OtherViews, HighlightViewMirrorsTheViewAboutTheFaceInView) {
  const CaseSpec spec = lab_case();
  const CaseSpec seen = highlight_view(spec);
  EXPECT_EQ(seen.camera.position, spec.camera.position);
  // The camera sees the +z face most; its centre is (0, 0, 0.5), its normal +z. The light's
  // direction there is the view's mirrored about the normal: (-x, -y, z) of it.
  const Vec3 to_camera{0.5, 0.3, 2.5};
  const std::vector<double>& light = seen.objects[0].uniforms[0].values;
  EXPECT_NEAR(light[0], -to_camera[0], 1e-9);
  EXPECT_NEAR(light[1], -to_camera[1], 1e-9);
  EXPECT_NEAR(light[2] - 0.5, to_camera[2], 1e-9);
  EXPECT_EQ(seen.objects[0].uniforms[1].values, light);
}

TEST(OtherViews, HighlightViewFollowsTheModelsTurnAndScale) {
  CaseSpec spec = lab_case();
  spec.camera.position = {3.0, 0.0, 0.0};
  spec.objects[0].model.axis = {0, 1, 0};
  spec.objects[0].model.degrees = 90;  // the +z face turned to +x, where the camera is
  spec.objects[0].model.scale = {1, 1, 2};
  const CaseSpec seen = highlight_view(spec);
  const std::vector<double>& light = seen.objects[0].uniforms[0].values;
  // The face's centre is (1, 0, 0) (0.5 scaled by 2, turned); seen head on, the light is where the camera is.
  EXPECT_NEAR(light[0], 3.0, 1e-9);
  EXPECT_NEAR(light[1], 0.0, 1e-9);
  EXPECT_NEAR(light[2], 0.0, 1e-9);
}

}  // namespace
}  // namespace sc
