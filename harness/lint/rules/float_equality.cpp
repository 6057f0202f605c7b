// float-equality: == and != on floating-point values that are results of arithmetic, which
// are almost never exactly equal to what they are compared with: a sum, a product, a length,
// a dot product, a local holding one of those. Comparing an input, a uniform, a texel or a
// constant with a constant (`if (mode == 1.0)`, `alpha == 0.0`, `depth != -1.0`) is how
// shaders test flags, keys and sentinels, whose values are exact: not reported; nor is a
// local compared with a constant it is also assigned (a "was it set" test).
//
// What a local holds is followed through the function in order (lint/value_flow.h): an
// assignment of arithmetic or an update (t *= 3.0, t++) makes it computed, per component
// (h.x = uv.x * 3.0 leaves h.y as it was), until an exact value replaces it (a = clamp(a, 0.0,
// 1.0)); a write after the comparison does not reach it, one later in a loop body does.
#include <map>
#include <set>
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"
#include "lint/value_flow.h"

namespace sc::lint {
namespace {

const char kComputed[] = "computed";  // the word for a value that arithmetic made

// Every constant each local (by symbol id) is given, whole or in a component or element, for
// the "was it set" test: `vec3 p = vec3(0.0); ... if (p.x != 0.0)`.
std::map<int, std::set<double>> assigned_constants(const TranslationUnit& unit) {
  std::map<int, std::set<double>> out;
  auto add = [&](const Expr* target, const Expr* value) {
    const Symbol* s = base_symbol(target);
    if (!s || s->kind != SymbolKind::local || !value || !value->value) return;
    out[s->id].insert(value->value->v.begin(), value->value->v.end());
  };
  walk_stmts(unit, [&](const Stmt& s) {
    for (const VarInit& v : s.vars)
      if (v.init && v.symbol->kind == SymbolKind::local && v.init->value)
        out[v.symbol->id].insert(v.init->value->v.begin(), v.init->value->v.end());
    for (const Expr* root : own_exprs(s))
      walk_exprs(root, [&](const Expr& e, const std::vector<const Expr*>&) {
        if (e.kind == ExprKind::assign && e.op == Op::assign) add(e.args[0], e.args[1]);
        return true;
      });
    return true;
  });
  return out;
}

// The type an operand is compared as: after the implicit conversion (1 == x compares floats).
bool floating(const Expr* e) {
  BaseType b = e->converted_to != BaseType::error ? e->converted_to : e->type.base;
  return b == BaseType::float_ || b == BaseType::double_;
}

class Walker : public ValueFlow {
 public:
  Walker(const StageUnit& unit, const TranslationUnit& ast, const std::map<int, std::set<double>>& constants,
         Findings& out)
      : ValueFlow(ast), unit_(unit), constants_(constants), out_(out) {}

 private:
  std::string value_of(const Expr* e, const State& s) const override { return computed(e, s) ? kComputed : ""; }

  std::string updated(const Expr& update, const Expr* target, const State& s) const override {
    const bool arithmetic = update.op == Op::add_assign || update.op == Op::sub_assign ||
                            update.op == Op::mul_assign || update.op == Op::div_assign || is_increment(update.op);
    return arithmetic ? kComputed : value_of(target, s);
  }

  void at_call(const Expr&, const State&) override {}

  void at_binary(const Expr& e, const State& s) override {
    if (e.op != Op::eq && e.op != Op::ne) return;
    if (!floating(e.args[0]) && !floating(e.args[1])) return;
    if (!computed(e.args[0], s) && !computed(e.args[1], s)) return;
    if (same_expr(e.args[0], e.args[1])) return;  // x != x: the NaN test, exact
    if (sentinel_test(e.args[0], e.args[1]) || sentinel_test(e.args[1], e.args[0])) return;
    if (!reported_.insert({e.loc.line, e.loc.column}).second) return;  // a loop's condition is walked twice
    out_.add(unit_, e.loc,
             std::string("floating-point comparison with '") + op_text(e.op) +
                 "' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. "
                 "abs(a - b) < 1e-5");
  }

  // True when `e` is the result of floating-point arithmetic (not a constant, a variable
  // read as it came in, a texel, or a conversion of an integer).
  bool computed(const Expr* e, const State& s, int depth = 0) const {
    if (!e || e->value || depth > 16) return false;
    switch (e->kind) {
      case ExprKind::binary:
        return e->op == Op::add || e->op == Op::sub || e->op == Op::mul || e->op == Op::div;
      case ExprKind::unary:
        return e->op == Op::neg && computed(e->args[0], s, depth + 1);
      case ExprKind::call:
        return computed_call(*e, s, depth);
      case ExprKind::name:
      case ExprKind::member:
      case ExprKind::swizzle: {
        std::string w;
        if (held(e, s, w)) return w == kComputed;  // a local, as the walk has it here
        return e->kind == ExprKind::swizzle && computed(e->args[0], s, depth + 1);
      }
      case ExprKind::index:
        return computed(e->args[0], s, depth + 1);
      case ExprKind::ternary:
        return computed(e->args[1], s, depth + 1) || computed(e->args[2], s, depth + 1);
      default:
        return false;
    }
  }

  bool computed_call(const Expr& e, const State& s, int depth) const {
    if (e.call == CallKind::constructor) {
      for (const Expr* a : e.args)
        if (computed(a, s, depth + 1)) return true;
      return false;
    }
    if (e.call != CallKind::builtin) return false;  // a function of the shader may return flags
    // Texels, selections and roundings are exact where they come from.
    for (const char* exact : {"texture", "textureLod", "texelFetch", "textureOffset", "texture2D", "texture3D",
                              "textureCube", "floor", "ceil", "round", "roundEven", "trunc", "sign", "step", "min",
                              "max", "clamp", "abs", "float", "intBitsToFloat", "uintBitsToFloat"})
      if (e.text == exact) return false;
    return true;
  }

  // True when `e` is (a component of) a local that is also given the constant `c` somewhere:
  // `vec3 p = vec3(0.0); ... if (p.x != 0.0)` asks whether a branch assigned it, which is exact.
  bool sentinel_test(const Expr* e, const Expr* c) const {
    double k;
    if (!constant_value(c, k)) return false;
    const Symbol* sym = base_symbol(e);
    if (!sym || sym->kind != SymbolKind::local || base_name(e) != strip_selections(e)) return false;
    auto it = constants_.find(sym->id);
    return it != constants_.end() && it->second.count(k) > 0;
  }

  // `e` without the swizzles and indexing around it: p.x -> p.
  static const Expr* strip_selections(const Expr* e) {
    while (e && (e->kind == ExprKind::swizzle || e->kind == ExprKind::index)) e = e->args[0];
    return e;
  }

  const StageUnit& unit_;
  const std::map<int, std::set<double>>& constants_;
  Findings& out_;
  std::set<std::pair<int, int>> reported_;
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
    const std::map<int, std::set<double>> constants = assigned_constants(*ast);
    for (const FunctionDecl* f : function_definitions(*ast)) Walker(unit, *ast, constants, out).function(*f);
  }
};

}  // namespace
std::unique_ptr<Rule> make_float_equality_rule() { return std::make_unique<FloatEquality>(); }
}  // namespace sc::lint
