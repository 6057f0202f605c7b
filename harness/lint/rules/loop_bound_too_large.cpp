// loop-bound-too-large: llvmpipe silently caps a shader invocation at 65535 loop
// iterations (a correct 100000-iteration loop returns after 65535), so a constant
// bound above that gives different images on llvmpipe and on a GPU.
#include <cmath>

#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

constexpr double kLlvmpipeLimit = 65535;

class LoopBoundTooLarge : public Rule {
 public:
  const char* id() const override { return "loop-bound-too-large"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a loop whose constant bound allows more than 65535 iterations (llvmpipe silently stops there)"; }
  const char* help() const override {
    return "llvmpipe ends a shader invocation's loops after 65535 iterations without any error, so the image "
           "differs from a GPU's. Keep loop bounds at or below 65535.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    TIntermNode* root = unit.root();
    if (!root) return;
    walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
      auto* loop = n->getAsLoopNode();
      if (!loop || !loop->getTest()) return true;
      auto* cmp = loop->getTest()->getAsBinaryNode();
      if (!cmp) return true;
      switch (cmp->getOp()) {
        case EOpLessThan: case EOpLessThanEqual: case EOpGreaterThan: case EOpGreaterThanEqual: case EOpNotEqual:
          break;
        default:
          return true;
      }
      double bound;
      if (!constant_value(cmp->getRight(), bound) && !constant_value(cmp->getLeft(), bound)) return true;
      // The step: ++/-- is 1, += c / -= c is c; anything else (*=, a variable) is not judged.
      double step = 1;
      if (TIntermTyped* term = loop->getTerminal()) {
        if (auto* b = term->getAsBinaryNode()) {
          if ((b->getOp() != EOpAddAssign && b->getOp() != EOpSubAssign) || !constant_value(b->getRight(), step))
            return true;
        } else if (!term->getAsUnaryNode()) {
          return true;
        }
      }
      step = std::fabs(step);
      if (step == 0 || std::fabs(bound) / step <= kLlvmpipeLimit) return true;
      const TSourceLoc& loc = loop->getLoc();
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.0f", std::fabs(bound) / step);
      out.add(unit, loc.line, token_column(unit, loc.line, loc.column, "for"),
              std::string("loop may run ") + buf + " iterations: llvmpipe silently stops after 65535, so the "
                  "result differs from a GPU's");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_loop_bound_too_large_rule() { return std::make_unique<LoopBoundTooLarge>(); }
}  // namespace sc::lint
