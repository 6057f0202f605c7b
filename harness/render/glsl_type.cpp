#include "render/glsl_type.h"

namespace sc {

GlslType glsl_type_from_name(const std::string& name) {
  GlslType t;
  t.name = name;
  auto vec = [&](GlslBase b, const std::string& prefix) {
    if (name.size() == prefix.size() + 4 && name.compare(0, prefix.size() + 3, prefix + "vec") == 0) {
      char n = name.back();
      if (n >= '2' && n <= '4') {
        t.base = b;
        t.components = n - '0';
        return true;
      }
    }
    return false;
  };
  if (name == "float") t.base = GlslBase::float_;
  else if (name == "int") t.base = GlslBase::int_;
  else if (name == "uint") t.base = GlslBase::uint_;
  else if (name == "bool") t.base = GlslBase::bool_;
  else if (vec(GlslBase::float_, "") || vec(GlslBase::int_, "i") || vec(GlslBase::uint_, "u") ||
           vec(GlslBase::bool_, "b")) {
  } else if (name == "mat2" || name == "mat3" || name == "mat4") {
    t.base = GlslBase::float_;
    t.components = t.columns = name.back() - '0';
  }
  return t;
}

}  // namespace sc
