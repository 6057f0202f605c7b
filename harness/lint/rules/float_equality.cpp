// float-equality: == and != on floating-point values that are results of arithmetic, which
// are almost never exactly equal to what they are compared with: a sum, a product, a length,
// a dot product, a local assigned one of those. Comparing an input, a uniform, a texel or a
// constant with a constant (`if (mode == 1.0)`, `alpha == 0.0`, `depth != -1.0`) is how
// shaders test flags, keys and sentinels, whose values are exact: not reported; nor is a
// local compared with a constant it is also assigned (a "was it set" test).
#include <map>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

class Computed {
 public:
  explicit Computed(const TranslationUnit& unit) : defs_(local_definitions(unit)) {}

  // True when `e` is the result of floating-point arithmetic (not a constant, a variable
  // read as it came in, a texel, or a conversion of an integer).
  bool operator()(const Expr* e, int depth = 0) const {
    if (!e || e->value || depth > 16) return false;
    switch (e->kind) {
      case ExprKind::binary:
        return e->op == Op::add || e->op == Op::sub || e->op == Op::mul || e->op == Op::div;
      case ExprKind::unary:
        return e->op == Op::neg && (*this)(e->args[0], depth + 1);
      case ExprKind::call:
        if (e->call == CallKind::constructor) {
          for (const Expr* a : e->args)
            if ((*this)(a, depth + 1)) return true;
          return false;
        }
        if (e->call != CallKind::builtin) return false;  // a function of the shader may return flags
        // Texels, selections and roundings are exact where they come from.
        for (const char* exact : {"texture", "textureLod", "texelFetch", "textureOffset", "texture2D", "texture3D",
                                  "textureCube", "floor", "ceil", "round", "roundEven", "trunc", "sign", "step",
                                  "min", "max", "clamp", "abs", "float", "intBitsToFloat", "uintBitsToFloat"})
          if (e->text == exact) return false;
        return true;
      case ExprKind::swizzle:
      case ExprKind::index:
        return (*this)(e->args[0], depth + 1);
      case ExprKind::ternary:
        return (*this)(e->args[1], depth + 1) || (*this)(e->args[2], depth + 1);
      case ExprKind::name: {
        const Symbol* s = e->symbol;
        if (!s || s->kind != SymbolKind::local) return false;
        auto it = defs_.find(s->id);
        if (it == defs_.end()) return false;
        for (const Expr* d : it->second)
          if ((*this)(d, depth + 1)) return true;
        return false;
      }
      default:
        return false;
    }
  }

  // True when `e` is (a component of) a local that is also given the constant `c` somewhere:
  // `vec3 p = vec3(0.0); ... if (p.x != 0.0)` asks whether a branch assigned it, which is exact.
  bool sentinel_test(const Expr* e, const Expr* c) const {
    double k;
    if (!constant_value(c, k)) return false;
    while (e && (e->kind == ExprKind::swizzle || e->kind == ExprKind::index)) e = e->args[0];
    if (!e || e->kind != ExprKind::name || !e->symbol || e->symbol->kind != SymbolKind::local) return false;
    auto it = defs_.find(e->symbol->id);
    if (it == defs_.end()) return false;
    for (const Expr* d : it->second)
      if (d->value)
        for (double v : d->value->v)
          if (v == k) return true;
    return false;
  }

 private:
  std::map<int, std::vector<const Expr*>> defs_;
};

class FloatEquality : public Rule {
 public:
  const char* id() const override { return rule_id::kFloatEquality; }
  // A note: 6 of 10 hand-checked findings on public shaders were right (docs/LINT.md); exact
  // tests of values that can only be 0 or 1 (a shadow sum / 8) look like arithmetic.
  Severity default_severity() const override { return Severity::note; }
  const char* doc() const override { return "== or != on the result of floating-point arithmetic (not on flags, keys or sentinels)"; }
  const char* help() const override {
    return "Computed floating-point values are rarely exactly equal to anything, and the result changes between "
           "drivers and precisions. Compare with a tolerance: abs(a - b) < 1e-5. Comparing an input, a uniform or "
           "a texel with a constant (a flag or a sentinel) is not reported.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    Computed computed(*ast);
    // The type an operand is compared as: after the implicit conversion (1 == x compares floats).
    auto floating = [](const Expr* e) {
      BaseType b = e->converted_to != BaseType::error ? e->converted_to : e->type.base;
      return b == BaseType::float_ || b == BaseType::double_;
    };
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (e.kind != ExprKind::binary || (e.op != Op::eq && e.op != Op::ne)) return true;
      if (!floating(e.args[0]) && !floating(e.args[1])) return true;
      if (!computed(e.args[0]) && !computed(e.args[1])) return true;
      if (computed.sentinel_test(e.args[0], e.args[1]) || computed.sentinel_test(e.args[1], e.args[0])) return true;
      out.add(unit, e.loc,
              std::string("floating-point comparison with '") + op_text(e.op) +
                  "' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. "
                  "abs(a - b) < 1e-5");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_float_equality_rule() { return std::make_unique<FloatEquality>(); }
}  // namespace sc::lint
