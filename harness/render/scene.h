// The scene's matrices, computed with GLM in double precision from the case's
// camera and model transforms (column-major, as GL expects).
#pragma once
#include <array>

#include "cases/case_spec.h"

namespace sc {

using Mat4 = std::array<double, 16>;

Mat4 model_matrix(const Transform& t);  // translate * rotate * scale, as the lab builds it
Mat4 view_matrix(const Camera& c);      // lookAt
Mat4 projection_matrix(const Camera& c, int width, int height);  // perspective, vertical fov

}  // namespace sc
