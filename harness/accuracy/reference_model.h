// The lighting models of the shipped reference shaders, evaluated on the CPU in
// double precision: the independent half of verify-golden. Which model an object
// uses is decided by its shaders' file names (docs/ACCURACY.md lists them); an
// object whose shaders are not a known pair has no reference model.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "cases/case_spec.h"

namespace sc {

enum class LightingModel {
  flat_colour,     // lighting_scene.frag: lightColor * objectColor
  lamp,            // lamp.frag: white
  basic_lighting,  // basic_lighting.frag: (0.1 ambient + diffuse) * objectColor
  specular,        // specular.frag: (ambient + diffuse + 0.5 pow(., 32) specular) * objectColor
  materials,       // materials.frag: light.* x material.* per Phong term
};

const char* lighting_model_name(LightingModel m);

// The model of an object's shader pair, or nothing (and `why`) when the pair is not
// one whose model shadercheck knows.
std::optional<LightingModel> lighting_model_of(const ShaderPaths& shaders, std::string& why);

// What a fragment of the model sees, in world space, as the shipped vertex
// shaders compute it (Normal = mat3(transpose(inverse(model))) * aNormal, not normalised).
struct SurfacePoint {
  std::array<double, 3> position{};
  std::array<double, 3> normal{};
};

// The colour (RGB, unclamped) the model gives `p` with the object's uniform values;
// unbound uniforms are zero and an unbound viewPos is the camera position, as the binder does.
std::array<double, 3> shade(LightingModel m, const ObjectSpec& object, const Camera& camera, const SurfacePoint& p);

}  // namespace sc
