// The context of the binding rules for one object of one case: the pair's active uniforms as
// the renderer sees them and run's plan for the object's values (render/binding_plan.h).
#pragma once
#include <string>
#include <vector>

#include "cases/case_spec.h"
#include "lint/rule.h"

namespace sc::lint {

// `main`: the object is the case's top-level draw (objects[0]), named by the case alone.
// Uniform block members are set apart: the renderer binds no value to them.
BindingContext binding_context(const StageUnit& vertex, const StageUnit& fragment,
                               const std::vector<ReflectedUniform>& reflected, const std::string& case_file,
                               const ObjectSpec& object, bool main);

}  // namespace sc::lint
