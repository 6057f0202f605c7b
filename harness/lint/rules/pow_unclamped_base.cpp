// pow-unclamped-base: pow(x, y) is undefined for x < 0 (and for x == 0 with y <= 0).
// The classic case is the specular term pow(dot(viewDir, reflectDir), shininess)
// without max(..., 0.0): behind the highlight dot() goes negative and drivers return
// NaN, 0 or garbage. Like D3D's X3571 ("pow(f, e) will not work for negative f").
//
// It reports a base that is negative by construction where nothing clamps it: a dot product,
// a negation, a sine or cosine, a direction (normalize, reflect, cross), or a local (or a
// member of one) whose value at the call is one of those, followed through the function's
// assignments in order (`s = dot(v, r); s = max(s, 0.0); pow(s, e)` is clamped); max() or
// clamp() at a negative bound (-1.0) does not clamp. A uniform, an input or a texel is not
// judged: only the application knows its range.
#include <map>
#include <set>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"
#include "lint/value_flow.h"

namespace sc::lint {
namespace {

// Why a value may be negative; "" when nothing says it may.
using Reason = std::string;
const char kNegativeConstant[] = "a negative constant";
// Ends a reason whose max() or clamp() has a negative lower bound: it clamps, just not at 0.
const char kNegativeBound[] = " whose max() or clamp() has a negative lower bound";

bool is_call(const Expr* e, std::initializer_list<const char*> names) {
  if (!e || e->kind != ExprKind::call || e->call != CallKind::builtin) return false;
  for (const char* n : names)
    if (e->text == n) return true;
  return false;
}

// Values that are >= 0 whatever their inputs (for `1.0 - max(x, 0.0)`-style bounds).
bool non_negative(const Expr* e) {
  if (!e) return false;
  if (e->value) {
    for (double v : e->value->v)
      if (!(v >= 0)) return false;
    return !e->value->v.empty();
  }
  if (is_call(e, {"abs", "length", "distance", "exp", "exp2", "sqrt", "inversesqrt", "smoothstep"})) return true;
  if (is_call(e, {"max"}) && e->args.size() == 2) return non_negative(e->args[0]) || non_negative(e->args[1]);
  if (is_call(e, {"clamp"}) && e->args.size() == 3) return non_negative(e->args[1]);
  return false;
}

// Why a value may be negative, followed through the function's locals.
class Walker : public ValueFlow {
 public:
  Walker(const StageUnit& unit, const TranslationUnit& ast, Findings& out) : ValueFlow(ast), unit_(unit), out_(out) {}

 private:
  std::string value_of(const Expr* e, const State& s) const override { return negative(e, s); }

  std::string updated(const Expr& update, const Expr* target, const State& s) const override {
    switch (update.op) {
      case Op::add_assign: case Op::sub_assign: case Op::mul_assign: case Op::div_assign: {
        Reason r = negative(target, s);
        return r.empty() ? negative(update.args[1], s) : r;
      }
      default:
        return negative(target, s);  // ++, %=, shifts...: what it held
    }
  }

  void at_call(const Expr& e, const State& s) override {
    if (is_builtin_call(e, "pow") && e.args.size() == 2 && !e.value) check(e, s);
  }

  Reason negative(const Expr* e, const State& s, int depth = 0) const {
    if (!e || depth > 32) return "";
    if (e->value) {
      for (double v : e->value->v)
        if (v < 0) return kNegativeConstant;
      return "";
    }
    switch (e->kind) {
      case ExprKind::name:
      case ExprKind::member: {  // a local or a member of one (t.spec = dot(n, l)); not a uniform's
        std::string w;
        return held(e, s, w) ? w : "";
      }
      case ExprKind::unary:
        if (e->op == Op::neg) return "a negation";
        return e->op == Op::plus ? negative(e->args[0], s, depth + 1) : "";
      case ExprKind::binary:
        switch (e->op) {
          case Op::sub:
            // A difference is not judged by itself: in the held-out corpus nearly every one was
            // kept in range by what it subtracts (1.0 - cosTheta, 1.0 - c * c, a guard). What
            // is subtracted from may still be: dot(v, r) - 0.5.
            return negative(e->args[0], s, depth + 1);
          case Op::add: {
            // x + c where c is at least what x can go below zero: r.z + 1.0 with r a unit
            // direction (a sphere map's m), 0.4 * dot(n, l) + 0.6 (half-Lambert).
            double c;
            for (int k = 0; k < 2; ++k)
              if (constant_value(e->args[k], c) && offset_covers(e->args[1 - k], c, s)) return "";
            Reason a = negative(e->args[0], s, depth + 1);
            return a.empty() ? negative(e->args[1], s, depth + 1) : a;
          }
          case Op::mul:
            if (same_expr(e->args[0], e->args[1])) return "";  // s * s: a square
            [[fallthrough]];
          case Op::div: {
            Reason a = negative(e->args[0], s, depth + 1);
            return a.empty() ? negative(e->args[1], s, depth + 1) : a;
          }
          default:
            return "";
        }
      case ExprKind::ternary: {
        Reason a = negative(e->args[1], s, depth + 1);
        return a.empty() ? negative(e->args[2], s, depth + 1) : a;
      }
      case ExprKind::swizzle: {  // a component of a local as it was last written (d.x = 0.5)
        std::string w;
        if (held(e, s, w)) return w;
        return negative(e->args[0], s, depth + 1);
      }
      case ExprKind::index:
        return negative(e->args[0], s, depth + 1);
      case ExprKind::call:
        return call(*e, s, depth);
      default:
        return "";
    }
  }

  // True when x + c >= 0 for a unit-range x: one component of a direction vector, a dot
  // product (of unit vectors, in [-1, 1]), a sine or a cosine, times k, with c >= |k|
  // (0.5 + 0.5 * sin(time) is in [0, 1]).
  bool offset_covers(const Expr* x, double c, const State& s) const {
    double k = 1;
    if (x->kind == ExprKind::binary && x->op == Op::mul)
      for (int i = 0; i < 2; ++i)
        if (constant_value(x->args[i], k)) {
          x = x->args[1 - i];
          break;
        }
    if (c < (k < 0 ? -k : k)) return false;
    if (is_call(x, {"dot", "sin", "cos"})) return true;
    return x->kind == ExprKind::swizzle && x->swizzle.size() == 1 && negative(x->args[0], s) == "a direction vector";
  }

  // True where a condition bounds `x` from below: x > y, x >= y, y < x or y <= x (if (spec >
  // 0.0) pow(spec, n); theta > cutOff ? pow(theta, n) : 0.0; after if (theta <= cutOff)
  // return 0.0;): the author has seen to its range.
  bool guarded(const Expr* x) const {
    for (const Held& h : holding()) {
      const Expr* c = h.condition;
      if (c->kind != ExprKind::binary) continue;
      const bool above = h.negated ? c->op == Op::le || c->op == Op::lt : c->op == Op::ge || c->op == Op::gt;
      const bool below = h.negated ? c->op == Op::ge || c->op == Op::gt : c->op == Op::le || c->op == Op::lt;
      if (above && same_expr(c->args[0], x)) return true;  // x > y
      if (below && same_expr(c->args[1], x)) return true;  // y < x
    }
    return false;
  }

  Reason call(const Expr& e, const State& s, int depth) const {
    if (e.call == CallKind::constructor) {
      for (const Expr* a : e.args)
        if (Reason r = negative(a, s, depth + 1); !r.empty()) return r;
      return "";
    }
    if (e.call != CallKind::builtin) return "";
    if (non_negative(&e)) return "";
    const auto& a = e.args;
    if (e.text == "dot")  // dot(v, v) is a squared length
      return a.size() == 2 && !(a[0]->kind == ExprKind::name && a[1]->kind == ExprKind::name && a[0]->symbol &&
                                a[0]->symbol == a[1]->symbol)
                 ? "a dot product"
                 : "";
    if (is_call(&e, {"sin", "cos", "tan", "asin", "atan", "sinh", "tanh"})) return "a sine, cosine or tangent";
    if (is_call(&e, {"normalize", "reflect", "refract", "cross", "faceforward"})) return "a direction vector";
    if (is_call(&e, {"min", "mix"})) {
      for (size_t i = 0; i < a.size() && i < 2; ++i)
        if (Reason r = negative(a[i], s, depth + 1); !r.empty()) return r;
    }
    if (is_call(&e, {"max", "clamp"}) && a.size() >= 2) return below_bound(a[0], a[1], s, depth);
    return "";
  }

  // max(x, lo) and clamp(x, lo, hi) with a lower bound that may itself be negative (-1.0):
  // they keep x from going below lo, not below zero. Only where x may be negative too (so
  // clamp(u, -1.0, 1.0) of a uniform is not judged, nor a bound that is a uniform).
  Reason below_bound(const Expr* x, const Expr* lo, const State& s, int depth) const {
    const Reason rx = negative(x, s, depth + 1), rlo = negative(lo, s, depth + 1);
    if (rx.empty() || rlo.empty()) return "";
    // max() is symmetric: name what varies rather than the constant bound.
    const Reason r = rx == kNegativeConstant ? rlo : rx;
    return r.find(kNegativeBound) != std::string::npos ? r : r + kNegativeBound;
  }

  void check(const Expr& pow, const State& s) {
    const Expr* base = pow.args[0];
    if (base->type.is_error()) return;  // an unknown base proves nothing either way
    Reason why = guarded(base) ? "" : negative(base, s);
    if (why.empty() || !reported_.insert({pow.loc.line, pow.loc.column}).second) return;
    const std::string name = spelled_variable(base);  // s, t.spec
    std::string what = name.empty() ? why : "'" + name + "' (" + why + ")";
    const bool bounded = why.find(kNegativeBound) != std::string::npos;
    // pow(x, 2.0) squares a value whose sign is part of the formula: clamping it would be wrong.
    double y;
    const bool square = constant_value(pow.args[1], y) && y == 2.0;
    out_.add(unit_, pow.loc,
             "pow() base may be negative: it is " + what + (bounded ? "" : " and nothing clamps it") +
                 " (the result is undefined for x < 0); " +
                 (square ? "to square it, write x * x" : "clamp it, e.g. pow(max(x, 0.0), y)"));
  }

  const StageUnit& unit_;
  Findings& out_;
  std::set<std::pair<int, int>> reported_;
};

class PowUnclampedBase : public Rule {
 public:
  const char* id() const override { return rule_id::kPowUnclampedBase; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override {
    return "pow() whose base may be negative (a dot product, a negation, a sine...) and is not clamped: undefined "
           "for negative bases";
  }
  const char* help() const override {
    return "pow(x, y) is undefined when x < 0 (and when x == 0 and y <= 0). The unclamped specular term "
           "pow(dot(viewDir, reflectDir), shininess) turns negative behind the highlight. Clamp the base: "
           "pow(max(dot(viewDir, reflectDir), 0.0), shininess).";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    for (const FunctionDecl* f : function_definitions(*ast)) Walker(unit, *ast, out).function(*f);
  }
};

}  // namespace
std::unique_ptr<Rule> make_pow_unclamped_base_rule() { return std::make_unique<PowUnclampedBase>(); }
}  // namespace sc::lint
