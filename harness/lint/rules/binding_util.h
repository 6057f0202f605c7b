// Shared by the three binding rules: where a case's uniform names lead in the pair's
// declarations. What a value binds is run's decision (BindingContext::plan), not theirs.
#pragma once
#include <string>

#include "lint/rule.h"

namespace sc::lint {

// What a case's name for a uniform ("material.shine", "lights[5].position") is in the
// declarations of the pair, whatever the compiler kept.
struct DeclaredName {
  enum class Kind { none, uniform, block_member } kind = Kind::none;
  std::string block;  // block_member: the uniform block's name ("Lights")
};
DeclaredName find_declared(const BindingContext& ctx, const std::string& name);

// "material.ambient" -> "material", "lights[1].position" -> "lights".
inline std::string top_level_name(const std::string& name) { return name.substr(0, name.find_first_of(".[")); }

// The declaration of the uniform a GL name belongs to, in the fragment stage first; null
// (and `where` untouched) when neither stage's tree has it.
const Symbol* uniform_declaration(const BindingContext& ctx, const std::string& name, const StageUnit*& where);

}  // namespace sc::lint
