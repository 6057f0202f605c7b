// constant-nan-inf: glslang folds constant expressions; a folded NaN or Inf is exact
// evidence of undefined behaviour (1.0/0.0, pow(-2.0, 0.5), normalize(vec3(0)),
// sqrt(-1.0), log(0.0)). The value a GPU produces for them differs between drivers.
#include <cmath>
#include <set>

#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

class ConstantNanInf : public Rule {
 public:
  const char* id() const override { return "constant-nan-inf"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a constant expression that folds to NaN or Inf (1.0/0.0, pow(-2.0, 0.5), normalize(vec3(0)))"; }
  const char* help() const override {
    return "The compiler folded this constant expression to NaN or infinity, which means it divides by zero, takes "
           "pow/sqrt/log outside their domain or normalizes a zero vector. Drivers disagree on what such values "
           "do (an 8-bit target stores NaN as 0); compute a defined value instead.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    TIntermNode* root = unit.root();
    if (!root) return;
    std::set<int> lines;
    walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
      if (auto* a = n->getAsAggregate())
        if (a->getOp() == EOpLinkerObjects) return false;
      auto* c = n->getAsConstantUnion();
      if (!c) return true;
      const auto& arr = c->getConstArray();
      bool nan = false, inf = false;
      for (int i = 0; i < arr.size(); ++i) {
        if (arr[i].getType() != EbtFloat && arr[i].getType() != EbtDouble) continue;
        double v = arr[i].getDConst();
        nan = nan || std::isnan(v);
        inf = inf || std::isinf(v);
      }
      if (!nan && !inf) return true;
      int line = c->getLoc().line;
      if (!lines.insert(line).second) return true;  // one finding per line
      out.add(unit, line, c->getLoc().column,
              std::string("constant expression folds to ") + (nan ? "NaN" : "infinity") +
                  ": undefined behaviour (division by zero, pow/sqrt/log of an invalid argument or "
                  "normalize of a zero vector)");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_constant_nan_inf_rule() { return std::make_unique<ConstantNanInf>(); }
}  // namespace sc::lint
