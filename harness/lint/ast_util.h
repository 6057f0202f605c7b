// Small helpers over glslang's AST shared by the rules.
#pragma once
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glslang/MachineIndependent/localintermediate.h>

namespace sc::lint {


using glslang::TIntermTyped;

// Pre-order walk over every node, with the chain of ancestors (nearest last).
// The callback returns false to skip a node's children.
using Visitor = std::function<bool(TIntermNode* node, const std::vector<TIntermNode*>& parents)>;
void walk(TIntermNode* root, const Visitor& visit);

// The function definitions at the root (EOpFunction aggregates), e.g. "main(".
std::vector<glslang::TIntermAggregate*> function_definitions(TIntermNode* root);
// The body of each definition (skipping the parameter list).
TIntermNode* function_body(glslang::TIntermAggregate* fn);
std::string function_name(const glslang::TIntermAggregate* fn);  // "main" (without the "(...")

// The variable an l-value expression is rooted at: a.b[2].xy -> a. Null otherwise.
glslang::TIntermSymbol* base_symbol(TIntermNode* node);
std::string symbol_name(const glslang::TIntermSymbol* s);

bool is_assignment(glslang::TOperator op);      // =, +=, -=, ...
bool is_constant_node(TIntermNode* node);       // a folded constant
// The value of a scalar constant (first component), false if not a constant.
bool constant_value(TIntermNode* node, double& out);

// The definitions main() can reach through calls (main first). GL drops the rest, and
// so do the use analyses below: a uniform read only by a function nobody calls is unused.
std::vector<glslang::TIntermAggregate*> reachable_functions(TIntermNode* root);
// Per user function (by mangled name): which parameters are out/inout, so a call's
// arguments in those places count as writes.
std::map<std::string, std::vector<bool>> out_parameters(TIntermNode* root);

// How global variables are used by the function bodies of one stage: names that are
// written (assigned, or passed as out/inout to a user function) and read.
struct GlobalUse {
  std::set<std::string> written, read;
  std::map<std::string, glslang::TSourceLoc> first_read;
};
GlobalUse global_use(TIntermNode* root);

// Every expression assigned to each local variable (by symbol id), in source order.
std::map<long long, std::vector<TIntermTyped*>> local_definitions(TIntermNode* root);

// The global variables the stage declares (the EOpLinkerObjects list, unused ones included).
std::vector<glslang::TIntermSymbol*> linker_objects(TIntermNode* root);
const glslang::TIntermSymbol* find_linker_object(TIntermNode* root, const std::string& name);

// True when `node` or anything below it satisfies `pred`.
bool any_node(TIntermNode* node, const std::function<bool(TIntermNode*)>& pred);

}  // namespace sc::lint
