// loop-unbounded: for(;;) / while(true) with no break, return or discard inside. llvmpipe
// stops after 65535 iterations, softpipe and GPUs hang (and a GPU reset kills the desktop).
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

class LoopUnbounded : public Rule {
 public:
  const char* id() const override { return "loop-unbounded"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a loop with no condition (or a constant true one) and no break, return or discard"; }
  const char* help() const override {
    return "Nothing ends this loop. llvmpipe silently stops a shader invocation after 65535 iterations; softpipe "
           "and real GPUs hang until the driver resets. Give the loop a bound.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    TIntermNode* root = unit.root();
    if (!root) return;
    walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
      auto* loop = n->getAsLoopNode();
      if (!loop) return true;
      double v = 0;
      TIntermTyped* test = loop->getTest();
      bool forever = !test || (constant_value(test, v) && v != 0);
      if (!forever) return true;
      bool exits = any_node(loop->getBody(), [](TIntermNode* c) {
        auto* br = c->getAsBranchNode();
        return br && (br->getFlowOp() == EOpBreak || br->getFlowOp() == EOpReturn || br->getFlowOp() == EOpKill);
      });
      if (exits) return true;
      const TSourceLoc& loc = loop->getLoc();
      int col = token_column(unit, loc.line, loc.column, loop->testFirst() ? (test ? "while" : "for") : "do");
      if (col == loc.column) col = token_column(unit, loc.line, loc.column, "while");
      out.add(unit, loc.line, col,
              "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_loop_unbounded_rule() { return std::make_unique<LoopUnbounded>(); }
}  // namespace sc::lint
