// constant-nan-inf: the front end folds constant expressions (in double precision); a
// folded NaN or Inf is exact evidence of undefined behaviour (1.0/0.0, pow(-2.0, 0.5),
// normalize(vec3(0)), sqrt(-1.0), log(0.0)) or of an overflow (exp(100.0), 1e30 * 1e30: +inf
// in 32-bit float, though finite in the double the folding uses). The value a GPU produces
// for them differs between drivers.
//
// What is reported is where a NaN or an infinity first appears: a node whose value is not
// finite (in its own precision) while its operands' are. So a constant that folds finite
// around one (1.0 / (1.0 / 0.0) is 0, clamp(0.0 / 0.0, 0.0, 1.0), (0.0 / 0.0) != 1.0) is
// reported, and a const variable's infinity is not again where the variable is used
// (kInf * 2.0): its initializer was. Reported where the outermost constant expression
// starts, once per line.
#include <cmath>
#include <set>
#include <string>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

// The smallest magnitude that a float rounds to infinity: 2^128 - 2^103 (FLT_MAX plus half
// its last unit, as round-to-nearest-even takes it).
const double kFloatOverflow = std::ldexp(1.0, 128) - std::ldexp(1.0, 103);

bool component_bad(double v, BaseType base) {
  return std::isnan(v) || std::isinf(v) || (base == BaseType::float_ && std::fabs(v) >= kFloatOverflow);
}

// True when some component of e's folded value is NaN or infinite in e's precision.
bool not_finite(const Expr& e) {
  if (!e.value) return false;
  for (double v : e.value->v)
    if (component_bad(v, e.value->base)) return true;
  return false;
}

bool has_nan(const Expr& e) {
  if (!e.value) return false;
  for (double v : e.value->v)
    if (std::isnan(v)) return true;
  return false;
}

// The first node (pre-order) of a constant tree that makes a NaN or an infinity out of finite
// operands. A const variable's reference is no origin (its initializer is), nor anything
// computed from it.
const Expr* origin_in(const Expr* e) {
  if (!e || !e->value || e->kind == ExprKind::name) return nullptr;
  bool operand_bad = false;
  for (const Expr* a : e->args) {
    if (const Expr* o = origin_in(a)) return o;
    operand_bad = operand_bad || (a && not_finite(*a));
  }
  return not_finite(*e) && !operand_bad ? e : nullptr;
}

bool zero_component(const Expr* e) {
  if (!e || !e->value) return false;
  for (double v : e->value->v)
    if (v == 0) return true;
  return false;
}

// An infinity that no division by zero or pole of a function made: the value is too large
// for its type (exp(100.0), 1e30 * 1e30, the literal 1e39).
bool is_overflow(const Expr& origin) {
  if (has_nan(origin)) return false;
  if (origin.kind == ExprKind::binary && origin.op == Op::div) return !zero_component(origin.args[1]);
  if (origin.kind == ExprKind::call && origin.call == CallKind::builtin) {
    static const std::set<std::string> poles = {"log", "log2", "inversesqrt", "atanh", "mod", "tan"};
    if (poles.count(origin.text)) return false;
    if (origin.text == "pow") return !zero_component(origin.args[0]);
  }
  return true;
}

std::string message(const Expr& outer, const Expr& origin) {
  const char* word = has_nan(origin) ? "NaN" : "infinity";
  std::string head = not_finite(outer)
                         ? std::string("constant expression folds to ") + (has_nan(outer) ? "NaN" : "infinity")
                         : std::string("constant expression computes ") + word + " on the way to its value";
  if (!is_overflow(origin))
    return head + ": undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid "
                  "argument or normalize of a zero vector)";
  bool single = origin.value->base == BaseType::float_;
  std::string msg = head + ": the value overflows (it exceeds the largest " +
                    (single ? "float, 3.4e38" : "double, 1.8e308") +
                    "), e.g. exp() of a large argument or a product of large numbers";
  // `double d = 1e100;`: the literal is a float, and only then a double.
  if (origin.kind == ExprKind::literal && single && origin.converted_to == BaseType::double_)
    msg += "; a double literal needs the lf suffix (" + origin.text + "lf)";
  return msg;
}

class ConstantNanInf : public Rule {
 public:
  const char* id() const override { return rule_id::kConstantNanInf; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a constant expression that folds to NaN or Inf (1.0/0.0, pow(-2.0, 0.5), normalize(vec3(0)))"; }
  const char* help() const override {
    return "The compiler folded this constant expression to NaN or infinity, or computes one inside it, which means "
           "it divides by zero, takes pow/sqrt/log/inversesqrt/asin/acos/atanh outside their domain, normalizes a "
           "zero vector or overflows the float range. Drivers disagree on what such values do (an 8-bit target "
           "stores NaN as 0); compute a defined value instead.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    std::set<int> lines;
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (!e.value) return true;
      // The outermost constant only: what is below it is part of the same constant.
      const Expr* origin = origin_in(&e);
      if (!origin || !lines.insert(e.begin.line).second) return false;  // one finding per line
      out.add(unit, e.begin, message(e, *origin));
      return false;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_constant_nan_inf_rule() { return std::make_unique<ConstantNanInf>(); }
}  // namespace sc::lint
