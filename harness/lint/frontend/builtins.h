// What GLSL declares before the first line of a shader: the built-in variables and
// functions of each version, profile and stage. They come from builtin_table.inc,
// generated from glslang's own built-in declarations by scripts/gen_glsl_builtins.py
// (not typed by hand): the overloads of every function with their parameter and result
// types, so max(vec3, float) is a vec3, texture(sampler2DShadow, vec3) a float, and
// modf's second parameter an `out`.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lint/frontend/ast.h"
#include "lint/stage.h"

namespace sc::lint {

// The language a shader is checked as: what #version says (or the default for a file without one).
struct BuiltinTarget {
  Stage stage = Stage::fragment;
  int version = 110;    // 110 ... 460, or 100 ... 320 for ES
  std::string profile;  // "core", "compatibility", "es" or "" (desktop: core from 150 on)
};

using BuiltinVariableSink =
    std::function<void(const std::string& name, const Type& type, Storage storage, const std::optional<Constant>& value)>;

// gl_Position, gl_FragCoord, gl_in, gl_MaxLights, the compatibility profile's state ... of `target`.
void declare_builtin_variables(const BuiltinTarget& target, const BuiltinVariableSink& sink);

// True when `name` is a built-in variable of some stage, version or extension (gl_Position,
// gl_FragCoord): a declaration of it is a redeclaration of the built-in, not a new variable.
bool is_builtin_variable_name(const std::string& name);

// Types a call of the built-in function `name`: picks the overload the arguments select
// (exact matches first, then implicit conversions), sets `result` to its type and marks the
// implicit conversions of `args`. False when `target` has no built-in of that name; `result` is
// an error type when the arguments fit no overload, or several with different results. A
// function of an extension (subgroupAdd, debugPrintfEXT) is known, with an error type.
bool builtin_call_type(const BuiltinTarget& target, const std::string& name, const std::vector<Expr*>& args,
                       Type& result);

// True when some overload of `name` with `arity` parameters writes argument `index` (an out or
// inout parameter: modf's second, uaddCarry's third).
bool builtin_writes_argument(const std::string& name, size_t index, size_t arity);

// True when some overload of `name` with `arity` parameters takes an integer (int or uint, scalar
// or vector) at `index`, in any version: an integer argument there may stay an integer. False
// for sqrt's or mix()'s weight, which convert an int argument to float.
bool builtin_takes_integer(const std::string& name, size_t index, size_t arity);

}  // namespace sc::lint
