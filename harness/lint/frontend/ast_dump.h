// A readable, stable text form of a syntax tree, for tests and for debugging the
// front end: one node per line, indented by depth, with its location, its type and
// (for constants) its folded value.
//   function main() -> void @4:6
//     declaration @6:5
//       local float x @6:11 =
//         binary / : float @6:19 = inf
#pragma once
#include <string>

#include "lint/frontend/ast.h"

namespace sc::lint {

std::string dump_tree(const SyntaxTree& tree);
std::string dump_expr(const Expr& e, int indent = 0);

}  // namespace sc::lint
