// pow-unclamped-base: pow(x, y) is undefined for x < 0 (and for x == 0 with y <= 0).
// The classic case is the specular term pow(dot(viewDir, reflectDir), shininess)
// without max(..., 0.0): behind the highlight dot() goes negative and drivers return
// NaN, 0 or garbage. Like D3D's X3571 ("pow(f, e) will not work for negative f").
#include <map>

#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

class NonNegative {
 public:
  explicit NonNegative(TIntermNode* root) : defs_(local_definitions(root)) {}

  // True when `n` is provably >= 0 (a small set of shapes, see docs/LINT.md).
  bool proven(TIntermNode* n, int depth = 0) const {
    if (!n || depth > 8) return false;
    if (auto* c = n->getAsConstantUnion()) {
      const auto& arr = c->getConstArray();
      for (int i = 0; i < arr.size(); ++i) {
        double v;
        switch (arr[i].getType()) {
          case EbtFloat: case EbtDouble: v = arr[i].getDConst(); break;
          case EbtInt: v = arr[i].getIConst(); break;
          case EbtUint: v = 0; break;
          default: return false;
        }
        if (!(v >= 0)) return false;
      }
      return true;
    }
    if (auto* s = n->getAsSymbolNode()) {
      if (s->getQualifier().storage != EvqTemporary) return false;
      auto it = defs_.find(s->getId());
      if (it == defs_.end() || it->second.empty()) return false;
      for (TIntermTyped* e : it->second)
        if (!proven(e, depth + 1)) return false;
      return true;
    }
    if (auto* a = n->getAsAggregate()) {
      auto& seq = a->getSequence();
      switch (a->getOp()) {
        case EOpMax:
          for (TIntermNode* arg : seq)
            if (proven(arg, depth + 1)) return true;
          return false;
        case EOpClamp:
          return seq.size() == 3 && proven(seq[1], depth + 1);
        case EOpSmoothStep:
        case EOpDistance:
          return true;
        case EOpTexture:
        case EOpTextureLod:
          // Colour textures (the gamma-correction case) hold values in [0, 1]; a float
          // texture with negative texels is the exception this rule lets through.
          return true;
        case EOpDot: {
          // dot(v, v) is a squared length.
          auto* a0 = seq.size() == 2 ? seq[0]->getAsSymbolNode() : nullptr;
          auto* a1 = seq.size() == 2 ? seq[1]->getAsSymbolNode() : nullptr;
          return a0 && a1 && a0->getId() == a1->getId();
        }
        case EOpMin:
        case EOpMix: {
          for (TIntermNode* arg : seq)
            if (!proven(arg, depth + 1)) return false;
          return true;
        }
        default:
          if (a->getOp() >= EOpConstructGuardStart && a->getOp() <= EOpConstructGuardEnd) {
            for (TIntermNode* arg : seq)
              if (!proven(arg, depth + 1)) return false;
            return !seq.empty();
          }
          return false;
      }
    }
    if (auto* u = n->getAsUnaryNode()) {
      switch (u->getOp()) {
        case EOpAbs: case EOpLength: case EOpExp: case EOpExp2: case EOpSqrt: case EOpInverseSqrt:
          return true;
        case EOpConvIntToFloat: case EOpConvUintToFloat:
          return proven(u->getOperand(), depth + 1);
        default:
          return false;
      }
    }
    if (auto* b = n->getAsBinaryNode()) {
      switch (b->getOp()) {
        case EOpAdd: case EOpMul: case EOpDiv: case EOpVectorTimesScalar: case EOpMatrixTimesScalar:
          return proven(b->getLeft(), depth + 1) && proven(b->getRight(), depth + 1);
        case EOpVectorSwizzle: case EOpIndexDirect: case EOpIndexIndirect:
          return proven(b->getLeft(), depth + 1);
        default:
          return false;
      }
    }
    return false;
  }

 private:
  std::map<long long, std::vector<TIntermTyped*>> defs_;
};

class PowUnclampedBase : public Rule {
 public:
  const char* id() const override { return "pow-unclamped-base"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "pow() whose base is not clamped with max/clamp/abs: undefined for negative bases"; }
  const char* help() const override {
    return "pow(x, y) is undefined when x < 0 (and when x == 0 and y <= 0). The unclamped specular term "
           "pow(dot(viewDir, reflectDir), shininess) turns negative behind the highlight. Clamp the base: "
           "pow(max(dot(viewDir, reflectDir), 0.0), shininess).";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    TIntermNode* root = unit.root();
    if (!root) return;
    NonNegative nonneg(root);
    walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
      auto* a = n->getAsAggregate();
      if (!a || a->getOp() != EOpPow || a->getSequence().size() != 2) return true;
      TIntermNode* base = a->getSequence()[0];
      if (nonneg.proven(base)) return true;
      const TSourceLoc& loc = a->getLoc();
      out.add(unit, loc.line, token_column(unit, loc.line, loc.column, "pow"),
              "pow() base may be negative (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_pow_unclamped_base_rule() { return std::make_unique<PowUnclampedBase>(); }
}  // namespace sc::lint
