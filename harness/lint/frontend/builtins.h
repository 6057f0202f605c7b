// What GLSL declares before the first line of a shader: the built-in variables of
// each stage and the built-in functions, typed by the genType rules of the GLSL 4.60
// specification (chapter 8): the result of max(vec3, float) is a vec3, of
// texture(sampler2DShadow, vec3) a float, of dot(v, v) a float.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lint/frontend/ast.h"
#include "lint/stage.h"

namespace sc::lint {

using BuiltinVariableSink =
    std::function<void(const std::string& name, const Type& type, Storage storage, const std::optional<Constant>& value)>;

// gl_Position, gl_FragCoord, gl_FragColor, the compatibility matrices, gl_MaxDrawBuffers ...
void declare_builtin_variables(Stage stage, const BuiltinVariableSink& sink);

// Types a call of the built-in function `name`: sets `result` and marks the implicit
// conversions of `args` (an int argument of sin() becomes a float). False when no
// built-in of that name exists; `result` is an error type when the arguments fit none.
bool builtin_call_type(const std::string& name, const std::vector<Expr*>& args, Type& result);

// The arguments a built-in function writes through out parameters (modf's second ...).
bool builtin_writes_argument(const std::string& name, size_t index);

}  // namespace sc::lint
