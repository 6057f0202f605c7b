// Constant folding of GLSL expressions in double precision, with integer semantics
// for int and uint (1/2 is 0, 32-bit wrap-around): literals, const variables,
// operators, constructors, swizzles, constant indexing and the built-in functions
// whose value the rules care about (pow(-2.0, 0.5) is NaN, 1.0/0.0 is +inf,
// normalize(vec3(0)) is NaN). What is undefined at compile time (an integer divided
// by zero, a shift by 32) is left unfolded.
#pragma once
#include <optional>

#include "lint/frontend/ast.h"

namespace sc::lint {

// The value of `e` from its operands' values (already folded), or nothing.
std::optional<Constant> fold(const Expr& e);

// `c` converted to the component type of `to` (same number of components), or
// nothing when `to` is not a plain scalar, vector or matrix or the shapes differ.
std::optional<Constant> convert_constant(const Constant& c, const Type& to);

}  // namespace sc::lint
