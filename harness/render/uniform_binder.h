// Matches a case's uniform values against a linked program's active uniforms.
// GL-free: the renderer reports the active uniforms, this decides what each one
// gets, and the renderer applies the result. Every active uniform gets a setting
// (zeros when nothing binds it), so a reused program starts each case from the
// same state and no value leaks from one case into the next.
#pragma once
#include <array>
#include <map>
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

// A sampler the case gives a texture: the unit its setting holds, and the value
// (an index into the `values` given to bind_uniforms) whose texture goes there.
struct SamplerBinding {
  int unit = 0;
  size_t value = 0;
};

struct Binding {
  std::vector<UniformSetting> settings;  // one per active uniform
  std::vector<SamplerBinding> samplers;  // one per active sampler the case gives a texture
  Diagnostics diagnostics;               // errors: values that do not fit; warnings: unused / unbound
};

// Uniform arrays as the shaders declare them: base name -> element count and how
// the size was written ("NR_POINT_LIGHTS"). GL reports only the active elements,
// so the declared size decides whether a case's `pointLights[4].position` is out
// of range (an error) or an element the program does not read (a warning).
struct DeclaredArray {
  int size = 0;
  std::string written;  // "4", "NR_POINT_LIGHTS"
};
using DeclaredArrays = std::map<std::string, DeclaredArray>;

// What bind_uniforms needs besides the values: the declared array sizes, and
// where to report a sampler the case never gives a texture (the object's
// `uniforms:` in the case file).
struct BindContext {
  DeclaredArrays arrays;
  SourcePos uniforms_pos;
};

// `case_file` locates diagnostics about values; `program_label` names the program
// in warnings about uniforms nothing binds (e.g. "shaders/phong.frag").
// `aliases` (a case's `aliases:`) are pairs of names for one thing: an active
// uniform named like one side that nothing binds takes the other side's value.
// An active uniform nothing binds gets a "did you mean" naming the case's unused
// value it most likely is (lightPos for light.position, by uniform_names_alike).
// What each value binds is plan_bindings' decision (render/binding_plan.h), which
// lint's case-* rules read too.
Binding bind_uniforms(const std::vector<ActiveUniform>& active, const std::vector<UniformValue>& values,
                      const BuiltinUniforms& builtins, const std::string& case_file,
                      const std::string& program_label,
                      const std::vector<std::pair<std::string, std::string>>& aliases = {},
                      const BindContext& context = {});

// True when two uniform names say the same thing in different spellings: equal
// once lower-cased, stripped of '.', '_' and digits-free separators and of array
// indices ([0]), with the usual abbreviations spelt out (pos/position, dir/direction,
// col/colour/color, norm/normal, amb/ambient, diff/diffuse, spec/specular):
// lightPos ~ light.position, mode[0] ~ mode.
bool uniform_names_alike(const std::string& a, const std::string& b);

// The candidate `name` most likely means: one alike (above), else the closest by
// edit distance (closest_match; of equally close ones, the name with letters added or
// left off at the end: mode for modes, not model); "" when none is close.
std::string likely_uniform(const std::string& name, const std::vector<std::string>& candidates);

// Checks one YAML value against one GLSL type; returns "" when it fits, else why
// not ("a list of 4 numbers, but vec3 needs 3"). `array_size` > 1 allows a
// whole-array value (not of matrices: those are set element by element).
std::string value_fit_error(const UniformValue& value, const glsl::Type& type, int array_size);

// Whether a case file can give a value to a uniform of this type: bool, int, uint
// and float scalars and vectors, float matrices. Samplers take textures instead
// (is_texture_sampler); doubles and the rest are left to GL's defaults.
bool case_settable(const glsl::Type& type);

// A sampler a case can give a texture: sampler2D (the chapters' only kind).
bool is_texture_sampler(const glsl::Type& type);

}  // namespace sc
