// Matches a case's uniform values against a linked program's active uniforms.
// GL-free: the renderer reports the active uniforms, this decides what each one
// gets, and the renderer applies the result. Every active uniform gets a setting
// (zeros when nothing binds it), so a reused program starts each case from the
// same state and no value leaks from one case into the next.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "cases/case_spec.h"
#include "core/diagnostic.h"
#include "render/renderer.h"

namespace sc {

// Values shadercheck supplies itself when the shader declares them and the case
// does not: model, view, projection (mat4) and viewPos (vec3, the camera position).
struct BuiltinUniforms {
  std::array<double, 16> model{}, view{}, projection{};
  Vec3 view_pos{0, 0, 0};
};

struct Binding {
  std::vector<UniformSetting> settings;  // one per active uniform
  Diagnostics diagnostics;               // errors: values that do not fit; warnings: unused / unbound
};

// `case_file` locates diagnostics about values; `program_label` names the program
// in warnings about uniforms nothing binds (e.g. "shaders/phong.frag").
Binding bind_uniforms(const std::vector<ActiveUniform>& active, const std::vector<UniformValue>& values,
                      const BuiltinUniforms& builtins, const std::string& case_file,
                      const std::string& program_label);

// Checks one YAML value against one GLSL type; returns "" when it fits, else why
// not ("a list of 4 numbers, but vec3 needs 3"). `array_size` > 1 allows a
// whole-array value.
std::string value_fit_error(const UniformValue& value, const GlslType& type, int array_size);

}  // namespace sc
