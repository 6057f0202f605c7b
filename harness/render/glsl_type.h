// GLSL uniform types as the binder understands them, independent of any GL header.
#pragma once
#include <string>

namespace sc {

enum class GlslBase { float_, int_, uint_, bool_, other };

struct GlslType {
  GlslBase base = GlslBase::other;
  int components = 1;  // per column: 1 for scalars, N for vecN, rows for matN
  int columns = 1;     // N for matN, 1 otherwise
  std::string name;    // "vec3", "mat4", "sampler2D" ...

  bool is_matrix() const { return columns > 1; }
  int scalar_count() const { return components * columns; }
};

GlslType glsl_type_from_name(const std::string& name);  // "vec3" -> {float_, 3, 1}; unknown -> other

}  // namespace sc
