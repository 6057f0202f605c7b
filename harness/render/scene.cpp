#include "render/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace sc {
namespace {

glm::dvec3 v3(const Vec3& v) { return {v[0], v[1], v[2]}; }

Mat4 to_array(const glm::dmat4& m) {
  Mat4 out;
  const double* p = glm::value_ptr(m);
  std::copy(p, p + 16, out.begin());
  return out;
}

}  // namespace

Mat4 model_matrix(const Transform& t) {
  glm::dmat4 m(1.0);
  m = glm::translate(m, v3(t.translate));
  if (t.degrees != 0) m = glm::rotate(m, glm::radians(t.degrees), glm::normalize(v3(t.axis)));
  m = glm::scale(m, v3(t.scale));
  return to_array(m);
}

Mat4 view_matrix(const Camera& c) { return to_array(glm::lookAt(v3(c.position), v3(c.target), v3(c.up))); }

Mat4 projection_matrix(const Camera& c, int width, int height) {
  return to_array(glm::perspective(glm::radians(c.fov), static_cast<double>(width) / height, c.near_plane,
                                   c.far_plane));
}

}  // namespace sc
