// loop-bound-too-large: llvmpipe (Mesa 22, Debian 12) silently stops a shader invocation's
// loops after 65535 iterations *in total*: one counter per invocation (shader functions are
// inlined), decremented at the end of every pass of every loop, checked there
// (gallivm/lp_bld_ir_common.c, lp_exec_endloop). Measured on Debian 12's llvmpipe: two
// sequential 40000-iteration loops give 40000 and 25534; nested 256 x 256 loops stop in
// the outer loop's 255th iteration; loops of a constant count up to 32 are unrolled by
// NIR and cost no pass. So the count is of passes: a for/while loop of n iterations costs
// n + 1 (its last, failing test is a pass too), a do-while n, plus n times the passes of the
// loops inside it; sequential loops add up.
//
// A loop is judged only when its counter, start, step and bound are all known constants
// (for (int i = 99990; i < 100000; ++i) runs 10; int n = 0; while (n < 100000) n += 100;
// runs 1000); anything else (a uniform bound, a step of *= 2) is not, and counts as one
// iteration. Calls are not followed: each function is counted from its start.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

constexpr double kLlvmpipeLimit = 65535;
constexpr double kUnrolled = 32;  // NIR unrolls a loop of a known count up to this (measured)

bool is_loop(const Stmt& s) { return s.kind == StmtKind::for_ || s.kind == StmtKind::while_ || s.kind == StmtKind::do_; }

bool is_counter_type(const Type& t) {
  return t.is_scalar() && !t.is_array() &&
         (t.base == BaseType::int_ || t.base == BaseType::uint_ || t.base == BaseType::float_ ||
          t.base == BaseType::double_);
}

// `e` names the counter (or converts it: float(i) < 1e5).
const Symbol* counter_of(const Expr* e) {
  if (e && e->kind == ExprKind::call && e->call == CallKind::constructor && e->args.size() == 1) e = e->args[0];
  if (!e || e->kind != ExprKind::name || !e->symbol || e->symbol->value || !is_counter_type(e->symbol->type))
    return nullptr;
  return e->symbol;
}

bool names(const Expr* e, const Symbol* s) { return e && e->kind == ExprKind::name && e->symbol == s; }

// The change to `s` that `e` makes (i++, --i, i += c, i -= c, i = i + c), false when `e` is no
// such step of `s`.
bool step_of(const Expr* e, const Symbol* s, double& step) {
  if (!e) return false;
  if ((e->kind == ExprKind::unary || e->kind == ExprKind::postfix) && is_increment(e->op) && names(e->args[0], s)) {
    step = e->op == Op::pre_inc || e->op == Op::post_inc ? 1 : -1;
    return true;
  }
  if (e->kind != ExprKind::assign || !names(e->args[0], s)) return false;
  double c = 0;
  if (e->op == Op::add_assign || e->op == Op::sub_assign) {
    if (!constant_value(e->args[1], c)) return false;
    step = e->op == Op::add_assign ? c : -c;
    return true;
  }
  const Expr* r = e->args[1];
  if (e->op != Op::assign || r->kind != ExprKind::binary || (r->op != Op::add && r->op != Op::sub) ||
      !names(r->args[0], s) || !constant_value(r->args[1], c))
    return false;
  step = r->op == Op::add ? c : -c;
  return true;
}

// Every expression of `st` (nested statements included) that writes `s`.
std::vector<const Expr*> writes_of(const TranslationUnit& ast, const Stmt* st, const Symbol* s) {
  std::vector<const Expr*> out;
  walk_exprs(st, [&](const Expr& e, const std::vector<const Expr*>&) {
    bool w = ((e.kind == ExprKind::assign && is_assignment(e.op)) ||
              ((e.kind == ExprKind::unary || e.kind == ExprKind::postfix) && is_increment(e.op))) &&
             base_symbol(e.args[0]) == s;
    if (e.kind == ExprKind::call) {
      std::vector<bool> written = written_arguments(ast, e);
      for (size_t i = 0; i < written.size(); ++i) w = w || (written[i] && base_symbol(e.args[i]) == s);
    }
    if (w) out.push_back(&e);
    return true;
  });
  return out;
}

// True when `body` holds a `continue` of its own loop (not of a nested one).
bool continues(const Stmt* s) {
  if (!s || is_loop(*s)) return false;
  if (s->kind == StmtKind::continue_) return true;
  if (continues(s->body) || continues(s->else_)) return true;
  for (const Stmt* c : s->stmts)
    if (continues(c)) return true;
  return false;
}

// The counter's value when the loop starts: its for-initializer, else the statement before
// the loop in the same block that sets it (a declaration or `i = c`). False when unknown.
bool start_of(const Stmt& loop, const std::vector<const Stmt*>& before, const Symbol* s, const TranslationUnit& ast,
              double& start) {
  auto from = [&](const Stmt* st, bool& decided) {
    decided = true;
    for (const VarInit& v : st->vars)
      if (v.symbol == s) return v.init && constant_value(v.init, start);
    if (st->kind == StmtKind::expression && st->expr && st->expr->kind == ExprKind::assign &&
        st->expr->op == Op::assign && names(st->expr->args[0], s))
      return constant_value(st->expr->args[1], start);
    decided = !writes_of(ast, st, s).empty();
    return false;
  };
  bool decided = false;
  if (loop.kind == StmtKind::for_ && loop.init) {
    bool ok = from(loop.init, decided);
    if (decided) return ok;
  }
  for (auto it = before.rbegin(); it != before.rend(); ++it) {
    bool ok = from(*it, decided);
    if (decided) return ok;
  }
  return false;
}

// How many iterations a loop runs, when its counter, start, step and bound are all known.
struct Trip {
  bool known = false;
  double n = 0;
};

// The passing tests of `t0 op bound` for t0, t0 + step, ...; false when they do not stop
// (a step away from the bound, a != that is stepped over).
bool passing_tests(Op op, double t0, double step, double bound, double& m) {
  auto snap = [](double q) { return std::fabs(q - std::round(q)) <= 1e-9 * std::fmax(1.0, std::fabs(q)) ? std::round(q) : q; };
  double q = snap((bound - t0) / step);
  bool holds = op == Op::lt ? t0 < bound : op == Op::le ? t0 <= bound : op == Op::gt ? t0 > bound
             : op == Op::ge ? t0 >= bound : t0 != bound;
  if (!holds) {
    m = 0;
    return true;
  }
  if (q < 0) return false;  // stepping away from the bound: it ends only by wrapping around, if at all
  switch (op) {
    case Op::lt: case Op::gt: m = std::ceil(q); return true;
    case Op::le: case Op::ge: m = std::floor(q) + 1; return true;
    case Op::ne: m = q; return q == std::floor(q);
    default: return false;
  }
}

Op mirrored(Op op) { return op == Op::lt ? Op::gt : op == Op::gt ? Op::lt : op == Op::le ? Op::ge : op == Op::ge ? Op::le : op; }

Trip trip_of(const Stmt& loop, const std::vector<const Stmt*>& before, const TranslationUnit& ast) {
  const Expr* cmp = loop.expr;
  if (!cmp || cmp->kind != ExprKind::binary) return {};
  Op op = cmp->op;
  if (op != Op::lt && op != Op::le && op != Op::gt && op != Op::ge && op != Op::ne) return {};
  const Expr* side = cmp->args[0];
  double bound = 0;
  if (!constant_value(cmp->args[1], bound)) {
    if (!constant_value(cmp->args[0], bound)) return {};
    side = cmp->args[1];
    op = mirrored(op);
  }
  if (!std::isfinite(bound)) return {};
  // The counter, maybe stepped in the condition itself (k++ < N, ++j < N).
  double cond_step = 0;
  bool pre = false;
  const Symbol* s = counter_of(side);
  if (!s && side && (side->kind == ExprKind::unary || side->kind == ExprKind::postfix) && is_increment(side->op)) {
    s = counter_of(side->args[0]);
    if (s) step_of(side, s, cond_step);
    pre = side->kind == ExprKind::unary;
  }
  if (!s) return {};
  double start = 0;
  if (!start_of(loop, before, s, ast, start)) return {};
  // Every other write to the counter must be a step: the for-expression, or a statement of the body's own.
  double step = cond_step, body_step = 0, x = 0;
  if (loop.step) {
    if (!step_of(loop.step, s, x)) return {};
    step += x;
  }
  std::vector<const Stmt*> top{loop.body};
  if (loop.body && loop.body->kind == StmtKind::compound) top.assign(loop.body->stmts.begin(), loop.body->stmts.end());
  size_t counted = 0;
  for (const Stmt* st : top)
    if (st && st->kind == StmtKind::expression && step_of(st->expr, s, x)) body_step += x, ++counted;
  if (writes_of(ast, loop.body, s).size() != counted) return {};  // a conditional or unknown write
  if (counted && continues(loop.body)) return {};                 // a continue may skip the step
  step += body_step;
  if (step == 0) return {};
  // The value the first test sees: a do-while's body has run once, ++j has stepped.
  double t0 = start + (pre ? cond_step : 0) + (loop.kind == StmtKind::do_ ? body_step : 0);
  double m = 0;
  if (!passing_tests(op, t0, step, bound, m)) return {};
  return {true, loop.kind == StmtKind::do_ ? m + 1 : m};
}

std::string count_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

// Walks one function's statements in order, counting llvmpipe's loop passes.
class PassCounter {
 public:
  PassCounter(const StageUnit& unit, const TranslationUnit& ast, Findings& out) : unit_(unit), ast_(ast), out_(out) {}

  void function(const FunctionDecl& f) {
    prefix_ = 0;
    crossed_ = false;
    statement(f.body, {}, false);
  }

 private:
  struct Cost {
    double passes = 0;
    bool reported = false;  // a loop in it was reported on its own
  };

  // The passes of executing `s` once. `before`: the statements before it in its block;
  // `in_known`: inside a loop of a known count, which counts `s` as part of itself.
  Cost statement(const Stmt* s, const std::vector<const Stmt*>& before, bool in_known) {
    Cost c;
    if (!s) return c;
    if (is_loop(*s)) return loop(*s, before, in_known);
    if (s->kind == StmtKind::if_) {
      double p0 = prefix_;
      Cost a = statement(s->body, {}, in_known);
      double p1 = prefix_;
      prefix_ = p0;
      Cost b = statement(s->else_, {}, in_known);
      prefix_ = std::fmax(p1, prefix_);  // one branch runs
      return {std::fmax(a.passes, b.passes), a.reported || b.reported};
    }
    std::vector<const Stmt*> seen;
    for (const Stmt* child : s->stmts) {
      Cost k = statement(child, seen, in_known);
      c.passes += k.passes;
      c.reported = c.reported || k.reported;
      seen.push_back(child);
    }
    return c;
  }

  Cost loop(const Stmt& s, const std::vector<const Stmt*>& before, bool in_known) {
    Trip t = trip_of(s, before, ast_);
    double p0 = prefix_;
    Cost body = statement(s.body, {}, in_known || t.known);
    if (!t.known) {
      // Counted as one iteration: its body once (whose loops added their passes to prefix_), and
      // one pass for the test.
      if (!in_known) prefix_ += 1;
      return {1 + body.passes, body.reported};
    }
    // The passes until its last iteration ends (what must stay within the limit for it to
    // finish), and all it costs (a for/while loop's failing test is one more pass).
    double needed = t.n * body.passes, all = needed;
    if (t.n > kUnrolled) {
      needed += t.n;
      all = needed + (s.kind == StmtKind::do_ ? 0 : 1);
    }
    bool reported = body.reported;
    if (!reported && needed > kLlvmpipeLimit) {
      report(s, t.n, needed, t.n > kLlvmpipeLimit ? "" : "with the loops inside it");
      reported = true;
    } else if (!in_known && !reported && !crossed_ && p0 > 0 && p0 + needed > kLlvmpipeLimit) {
      report(s, t.n, p0 + needed, "with the loops before it");
      reported = true;
    }
    if (!in_known) {
      prefix_ = p0 + all;
      crossed_ = crossed_ || reported;  // what comes later is cut too: one finding says so
    }
    return {all, reported};
  }

  void report(const Stmt& s, double n, double total, const char* why) {
    std::string msg = "loop may run " + count_text(n) + " iterations";
    if (*why) msg += ", " + count_text(total) + " passes " + why;
    msg += ": llvmpipe of Mesa 22 (Debian 12) silently stops after 65535";
    if (*why) msg += " loop passes in an invocation";
    msg += ", so the result differs from a GPU's there (Mesa 25's does not stop)";
    out_.add(unit_, s.loc, msg);
  }

  const StageUnit& unit_;
  const TranslationUnit& ast_;
  Findings& out_;
  double prefix_ = 0;     // passes before the current statement, in this function
  bool crossed_ = false;  // the limit was reached before: later loops are not reported again
};

class LoopBoundTooLarge : public Rule {
 public:
  const char* id() const override { return rule_id::kLoopBoundTooLarge; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a loop whose constant bound allows more than 65535 iterations (Mesa 22's llvmpipe, Debian 12's, silently stops there)"; }
  const char* help() const override {
    return "llvmpipe ends a shader invocation's loops after 65535 iterations in total (every loop's passes "
           "count, nested loops multiply) without any error, so the image differs from a GPU's. Keep loop "
           "bounds, and their products and sums, at or below 65535.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    PassCounter counter(unit, *ast, out);
    for (const FunctionDecl* f : function_definitions(*ast)) counter.function(*f);
  }
};

}  // namespace
std::unique_ptr<Rule> make_loop_bound_too_large_rule() { return std::make_unique<LoopBoundTooLarge>(); }
}  // namespace sc::lint
