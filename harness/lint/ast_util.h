// What the rules ask of a stage's syntax tree (lint/frontend/ast.h): walks, the
// functions main() reaches, how global variables are read and written, the values
// assigned to locals. All of it works on trees the front end built, whose depth is
// bounded, so the recursive walks here cannot exhaust the stack.
#pragma once
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "lint/frontend/ast.h"

namespace sc::lint {

// Pre-order walk over every expression, with the chain of enclosing expressions
// (nearest last; it restarts at each statement). Return false to skip the children.
using ExprVisitor = std::function<bool(const Expr& e, const std::vector<const Expr*>& parents)>;
void walk_exprs(const Expr* root, const ExprVisitor& visit);
void walk_exprs(const Stmt* root, const ExprVisitor& visit);            // the statements' expressions
void walk_exprs(const TranslationUnit& unit, const ExprVisitor& visit); // global initializers and every body

// Pre-order walk over statements. Return false to skip the children.
using StmtVisitor = std::function<bool(const Stmt& s)>;
void walk_stmts(const Stmt* root, const StmtVisitor& visit);
void walk_stmts(const TranslationUnit& unit, const StmtVisitor& visit);  // every function body

// The expressions directly inside statement `s` (condition, loop step, declarations'
// initializers...), in evaluation order, not those of nested statements.
std::vector<const Expr*> own_exprs(const Stmt& s);

std::vector<const FunctionDecl*> function_definitions(const TranslationUnit& unit);
// The definitions main() can reach through calls (main first). GL drops the rest, and so do
// the use analyses below: a uniform read only by a function nobody calls is unused.
std::vector<const FunctionDecl*> reachable_functions(const TranslationUnit& unit);
// The definitions a user call may run: its overload, or every same-named one of that arity
// when the call could not be resolved to one.
std::vector<const FunctionDecl*> call_targets(const TranslationUnit& unit, const Expr& call);

// Per argument of a call: true where the callee writes it (out/inout parameters of a user
// function, modf's second argument ...), so the argument counts as a write, not a read.
std::vector<bool> written_arguments(const TranslationUnit& unit, const Expr& call);

// The variable an l-value expression is rooted at: a.b[2].xy -> a. Null otherwise.
const Symbol* base_symbol(const Expr* e);
const Expr* base_name(const Expr* e);  // the name expression itself

bool is_assignment(Op op);          // =, +=, -=, ...
bool is_increment(Op op);           // ++ and --, prefix or postfix
bool is_builtin_call(const Expr& e, const char* name);
// The first component of a folded constant, false when `e` is not constant.
bool constant_value(const Expr* e, double& out);

// How global variables (and interface blocks) are used by the functions main()
// reaches: read (any reference that is not only an assignment's target) and
// written. A member of an anonymous block counts as its block.
struct GlobalUse {
  std::set<const Symbol*> read, written;
  std::set<std::string> read_names, written_names;
  bool reads(const std::string& name) const { return read_names.count(name) > 0; }
  bool writes(const std::string& name) const { return written_names.count(name) > 0; }
};
GlobalUse global_use(const TranslationUnit& unit);

// Every expression assigned to each local variable (by symbol id) with `=` or an
// initializer, in source order.
std::map<int, std::vector<const Expr*>> local_definitions(const TranslationUnit& unit);

// The file-scope variable named `name` with one of `storages`, or null.
const Symbol* find_global(const TranslationUnit& unit, const std::string& name, std::initializer_list<Storage> storages);
// The interface block named `block` (its type name) with one of `storages`, or null.
const Symbol* find_block(const TranslationUnit& unit, const std::string& block, std::initializer_list<Storage> storages);

// How the source spells a variable or a member chain of one ("fs_in.lightDir", "light.direction");
// "" for anything else.
std::string spelled_variable(const Expr* e);

// True when `a` and `b` are the same expression: same shape, operators, names and symbols.
bool same_expr(const Expr* a, const Expr* b);

// True when `e` or anything below it satisfies `pred`.
bool any_expr(const Expr* e, const std::function<bool(const Expr&)>& pred);

}  // namespace sc::lint
