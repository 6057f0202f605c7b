#include "accuracy/reference_render.h"

#include <cmath>
#include <limits>
#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "accuracy/reference_model.h"
#include "render/scene.h"

namespace sc {
namespace {

glm::dmat4 to_glm(const Mat4& m) { return glm::make_mat4(m.data()); }

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int face = -1;  // 0..5: -x, +x, -y, +y, -z, +z
};

// Slab test against [-0.5, 0.5]^3 in object space; the entry face gives the normal.
Hit intersect_unit_cube(const glm::dvec3& o, const glm::dvec3& d) {
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  int near_face = -1;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < -0.5 || o[a] > 0.5) return {};
      continue;
    }
    double t0 = (-0.5 - o[a]) / d[a], t1 = (0.5 - o[a]) / d[a];
    int f0 = 2 * a, f1 = 2 * a + 1;
    if (t0 > t1) std::swap(t0, t1), std::swap(f0, f1);
    if (t0 > t_near) t_near = t0, near_face = f0;
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far || t_far < 0 || t_near < 0) return {};  // the camera is never inside a cube here
  return {t_near, near_face};
}

}  // namespace

ReferenceImage render_reference(const CaseSpec& spec) {
  ReferenceImage out;
  out.width = spec.width;
  out.height = spec.height;
  std::vector<LightingModel> models;
  for (const ObjectSpec& o : spec.objects) {
    std::string why;
    std::optional<LightingModel> m = lighting_model_of(o.shaders, why);
    if (!m) {
      out.error = "'" + o.name + "': " + why;
      return out;
    }
    models.push_back(*m);
  }
  const glm::dmat4 vp = to_glm(projection_matrix(spec.camera, spec.width, spec.height)) * to_glm(view_matrix(spec.camera));
  const glm::dmat4 inv_vp = glm::inverse(vp);
  std::vector<glm::dmat4> model, inv_model;
  std::vector<glm::dmat3> normal_matrix;
  for (const ObjectSpec& o : spec.objects) {
    model.push_back(to_glm(model_matrix(o.model)));
    inv_model.push_back(glm::inverse(model.back()));
    normal_matrix.push_back(glm::dmat3(glm::transpose(glm::inverse(model.back()))));
  }
  const size_t n = static_cast<size_t>(spec.width) * spec.height;
  out.rgba.assign(n * 4, 0);
  out.surface.assign(n, -1);
  for (int y = 0; y < spec.height; ++y) {
    for (int x = 0; x < spec.width; ++x) {
      // Pixel centre in NDC; row 0 of the image is the top row (GL's last).
      const double nx = 2.0 * (x + 0.5) / spec.width - 1.0;
      const double ny = 1.0 - 2.0 * (y + 0.5) / spec.height;
      glm::dvec4 a = inv_vp * glm::dvec4(nx, ny, -1, 1), b = inv_vp * glm::dvec4(nx, ny, 1, 1);
      const glm::dvec3 origin = glm::dvec3(a) / a.w, dir = glm::dvec3(b) / b.w - origin;
      Hit best;
      int best_obj = -1;
      for (size_t k = 0; k < spec.objects.size(); ++k) {
        // t is the same world-space ray parameter in every object's space (affine maps keep it).
        glm::dvec3 lo = glm::dvec3(inv_model[k] * glm::dvec4(origin, 1));
        glm::dvec3 ld = glm::dvec3(inv_model[k] * glm::dvec4(dir, 0));
        Hit h = intersect_unit_cube(lo, ld);
        if (h.face >= 0 && h.t < best.t) best = h, best_obj = static_cast<int>(k);
      }
      double* px = &out.rgba[(static_cast<size_t>(y) * spec.width + x) * 4];
      if (best_obj < 0) {
        for (int c = 0; c < 4; ++c) px[c] = spec.clear[c];
        continue;
      }
      out.surface[static_cast<size_t>(y) * spec.width + x] = best_obj * 6 + best.face;
      glm::dvec3 object_normal(0);
      object_normal[best.face / 2] = (best.face % 2) ? 1.0 : -1.0;
      const glm::dvec3 world = origin + best.t * dir;
      const glm::dvec3 normal = normal_matrix[best_obj] * object_normal;
      SurfacePoint p{{world.x, world.y, world.z}, {normal.x, normal.y, normal.z}};
      std::array<double, 3> rgb = shade(models[best_obj], spec.objects[best_obj], spec.camera, p);
      px[0] = rgb[0], px[1] = rgb[1], px[2] = rgb[2], px[3] = 1.0;  // every shipped shader writes alpha 1
    }
  }
  out.ok = true;
  return out;
}

bool near_surface_change(const ReferenceImage& ref, int x, int y, int radius) {
  const int s = ref.surface[static_cast<size_t>(y) * ref.width + x];
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      int xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= ref.width || yy >= ref.height) continue;
      if (ref.surface[static_cast<size_t>(yy) * ref.width + xx] != s) return true;
    }
  return false;
}

}  // namespace sc
