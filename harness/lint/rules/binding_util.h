// Shared by the three binding rules: matching a case's uniform names to a program's.
#pragma once
#include <string>

#include "lint/rule.h"

namespace sc::lint {

// The active uniform a case value binds ("weights" binds "weights[0]"), or null.
inline const ReflectedUniform* bound_uniform(const BindingContext& ctx, const std::string& name) {
  for (const auto& u : ctx.uniforms)
    if (u.name == name || u.name == name + "[0]") return &u;
  return nullptr;
}

// "material.ambient" -> "material", "lights[1].position" -> "lights".
inline std::string top_level_name(const std::string& name) { return name.substr(0, name.find_first_of(".[")); }

}  // namespace sc::lint
