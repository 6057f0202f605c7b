// integer-division: `1/2` is 0 in GLSL. A division of two integers is reported where its
// quotient becomes a float: converted implicitly (a float variable's initializer or
// assignment, a float return value, a float parameter, an operand of float arithmetic or of a
// comparison with a float) or by a float constructor (float(a / b), vec2(1/2, 1/3)), or passed
// to a built-in that has no integer form of that parameter (sqrt(count / 2), mix()'s weight).
// The type the quotient goes to decides, not the words of the statement: an int variable, an
// int return value, an index, an array size, a loop bound or a comparison with an int keep it
// an integer, as meant.
//
// Two integer literals (7/2, -1/2, a macro's 1/3) are reported when the result is not exact,
// also through the integer arithmetic around them (1/2 + 1), on any tree the parser read
// (a syntax error elsewhere does not hide them). Other operands are judged on whole trees
// only, and not through arithmetic (float(count / 2 * 2) rounds down to even on purpose),
// except the idioms where truncation is meant: an index built-in divided into rows
// (gl_VertexID / 2, gl_InstanceID / 5) and a value that a `%` of the same function splits too.
#include <cstdio>
#include <set>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/frontend/builtins.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

std::string fmt_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// An integer literal operand (7, 0x10, 5u) or a negated one (-1): its value and spelling.
bool literal_operand(const Expr* e, long long& value, std::string& text) {
  if (!e) return false;
  if (e->kind == ExprKind::unary && e->op == Op::neg && literal_operand(e->args[0], value, text)) {
    value = -value;
    text = "-" + text;
    return true;
  }
  if (e->kind != ExprKind::literal || !e->type.is_integer() || !e->value || e->value->v.empty()) return false;
  value = static_cast<long long>(e->value->v[0]);
  text = e->text;
  return true;
}

bool is_float_base(BaseType b) { return b == BaseType::float_ || b == BaseType::double_; }

// `p` passes its operand `x`'s value on unchanged in type: -x, +x, a ?: branch, a comma's last
// operand, and (with `arithmetic`) integer + - * / % around it.
bool passes_on(const Expr& p, const Expr* x, bool arithmetic) {
  switch (p.kind) {
    case ExprKind::unary:
      return p.op == Op::neg || p.op == Op::plus;
    case ExprKind::ternary:
      return x != p.args[0];
    case ExprKind::comma:
      return x == p.args.back();
    case ExprKind::binary:
      return arithmetic && p.type.is_integer() &&
             (p.op == Op::add || p.op == Op::sub || p.op == Op::mul || p.op == Op::div || p.op == Op::mod);
    default:
      return false;
  }
}

// True when the built-in call `p` has no integer form of the parameter `x` is passed to, so
// the integer argument is converted to float (sqrt(int), mix(a, b, int)).
bool builtin_makes_float(const Expr& p, const Expr* x) {
  if (p.kind != ExprKind::call || p.call != CallKind::builtin || !x->type.is_integer()) return false;
  // floor(i / 2048) and trunc(i / n) drop the fraction anyway (floor of a negative quotient
  // differs, but that is what rounding toward zero is asked for, not a lost fraction).
  if (p.text == "floor" || p.text == "trunc") return false;
  for (size_t i = 0; i < p.args.size(); ++i)
    if (p.args[i] == x) return !builtin_takes_integer(p.text, i, p.args.size());
  return false;
}

// True when the value of `e` (whose enclosing expressions are `parents`, nearest last) ends up
// converted to float or double.
bool becomes_float(const Expr& e, const std::vector<const Expr*>& parents, bool arithmetic) {
  const Expr* x = &e;
  for (size_t k = parents.size();; x = parents[k]) {
    if (is_float_base(x->converted_to)) return true;
    if (k == 0) return false;
    const Expr& p = *parents[--k];
    if (p.kind == ExprKind::call && p.call == CallKind::constructor && p.type.is_floating() && !p.type.is_array())
      return true;
    if (builtin_makes_float(p, x)) return true;
    if (!passes_on(p, x, arithmetic)) return false;
  }
}

bool is_integer_division(const Expr& e) {
  return e.kind == ExprKind::binary && e.op == Op::div && e.type.is_integer() && e.args.size() == 2;
}

// The dividends that a `%` of the same function also splits: `x = i % n; y = i / n` takes an
// index apart into a grid, where truncation is the point.
std::set<const Symbol*> split_dividends(const TranslationUnit& ast) {
  std::set<const Symbol*> split;
  for (const FunctionDecl* f : function_definitions(ast))
    walk_exprs(f->body, [&](const Expr& e, const std::vector<const Expr*>&) {
      if ((e.kind == ExprKind::binary && e.op == Op::mod) || (e.kind == ExprKind::assign && e.op == Op::mod_assign))
        if (const Symbol* s = base_symbol(e.args[0])) split.insert(s);
      return true;
    });
  return split;
}

class IntegerDivision : public Rule {
 public:
  const char* id() const override { return rule_id::kIntegerDivision; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "integer division that truncates where a float was meant (1/2 is 0)"; }
  const char* help() const override {
    return "Both operands are integers, so the division truncates: 1/2 is 0 and 1/3*x is 0. Write float literals "
           "(1.0/2.0) or convert an operand: float(i) / 2.0.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    if (!unit.syntax) return;
    const TranslationUnit* whole = unit.ast();
    std::set<const Symbol*> split;
    if (whole) split = split_dividends(*whole);
    walk_exprs(unit.syntax->unit, [&](const Expr& e, const std::vector<const Expr*>& parents) {
      if (!is_integer_division(e)) return true;
      long long a = 0, b = 0;
      std::string ta, tb;
      if (literal_operand(e.args[0], a, ta) && literal_operand(e.args[1], b, tb)) {
        // Division by zero is a compile error; an exact quotient loses nothing.
        if (b != 0 && a % b != 0 && becomes_float(e, parents, true)) report_literals(unit, e, a, b, ta, tb, out);
        return true;
      }
      if (!whole) return true;
      // gl_VertexID / 2, gl_InstanceID / 5: an index divided into rows and columns.
      const Symbol* dividend = base_symbol(e.args[0]);
      if (dividend && (dividend->kind == SymbolKind::builtin || split.count(dividend))) return true;
      if (becomes_float(e, parents, false))
        out.add(unit, e.loc,
                "integer division converted to float: the fraction is lost before the conversion; "
                "divide as float, e.g. float(a) / float(b)");
      return true;
    });
  }

 private:
  static void report_literals(const StageUnit& unit, const Expr& e, long long a, long long b, const std::string& ta,
                              const std::string& tb, Findings& out) {
    out.add(unit, e.loc,
            "integer division " + ta + "/" + tb + " is " + std::to_string(a / b) + ", not " +
                fmt_double(static_cast<double>(a) / static_cast<double>(b)) + "; write " + std::to_string(a) +
                ".0/" + std::to_string(b) + ".0");
  }
};

}  // namespace
std::unique_ptr<Rule> make_integer_division_rule() { return std::make_unique<IntegerDivision>(); }
}  // namespace sc::lint
