// float-equality: == and != on floating-point values are almost never what a lighting
// shader means; interpolated and computed values are never exactly equal.
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

class FloatEquality : public Rule {
 public:
  const char* id() const override { return "float-equality"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "== or != between floating-point values"; }
  const char* help() const override {
    return "Computed and interpolated floating-point values are rarely exactly equal, and the result changes "
           "between drivers and precisions. Compare with a tolerance: abs(a - b) < 1e-5.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    TIntermNode* root = unit.root();
    if (!root) return;
    walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
      auto* b = n->getAsBinaryNode();
      if (!b || (b->getOp() != EOpEqual && b->getOp() != EOpNotEqual)) return true;
      TBasicType t = b->getLeft()->getType().getBasicType();
      if (t != EbtFloat && t != EbtDouble) return true;
      const TSourceLoc& loc = b->getLoc();
      out.add(unit, loc.line, loc.column,
              std::string("floating-point comparison with '") + (b->getOp() == EOpEqual ? "==" : "!=") +
                  "': exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_float_equality_rule() { return std::make_unique<FloatEquality>(); }
}  // namespace sc::lint
