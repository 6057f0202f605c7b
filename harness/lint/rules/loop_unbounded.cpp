// loop-unbounded: for(;;) / while(true) with nothing that leaves it. llvmpipe stops after
// 65535 iterations, softpipe and GPUs hang (and a GPU reset kills the desktop). A `break`
// leaves only its own innermost loop or switch, so one inside an inner loop or a switch is
// no way out of the outer loop; `return` and `discard` leave every loop.
#include <string>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

bool is_loop(const Stmt& s) { return s.kind == StmtKind::for_ || s.kind == StmtKind::while_ || s.kind == StmtKind::do_; }

// True for a condition that is true on every iteration: a constant that folds to true, or an
// `||` with such a side (`count > 0 || true`).
bool always_true(const Expr* e) {
  if (!e) return true;  // for (;;)
  double v = 0;
  if (constant_value(e, v)) return v != 0;
  if (e->kind == ExprKind::binary && e->op == Op::log_or) return always_true(e->args[0]) || always_true(e->args[1]);
  return false;
}

// True when `s` holds a statement that leaves the loop whose body it is part of: a return or
// a discard anywhere, a break only while `break_leaves` (outside nested loops and switches).
// The tree's depth is bounded (kMaxNesting), so the recursion is too.
bool leaves_loop(const Stmt* s, bool break_leaves) {
  if (!s) return false;
  switch (s->kind) {
    case StmtKind::return_:
    case StmtKind::discard:
      return true;
    case StmtKind::break_:
      return break_leaves;
    default:
      break;
  }
  if (is_loop(*s) || s->kind == StmtKind::switch_) break_leaves = false;  // its breaks are its own
  if (leaves_loop(s->body, break_leaves) || leaves_loop(s->else_, break_leaves)) return true;
  for (const Stmt* c : s->stmts)
    if (leaves_loop(c, break_leaves)) return true;
  return false;
}

bool has_break(const Stmt* body) {
  bool found = false;
  walk_stmts(body, [&](const Stmt& s) {
    found = found || s.kind == StmtKind::break_;
    return !found;
  });
  return found;
}

class LoopUnbounded : public Rule {
 public:
  const char* id() const override { return rule_id::kLoopUnbounded; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a loop with no condition (or a constant true one) and no break, return or discard"; }
  const char* help() const override {
    return "Nothing ends this loop. llvmpipe silently stops a shader invocation after 65535 iterations; softpipe "
           "and real GPUs hang until the driver resets. Give the loop a bound.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    walk_stmts(*ast, [&](const Stmt& loop) {
      if (!is_loop(loop) || !always_true(loop.expr) || leaves_loop(loop.body, true)) return true;
      std::string msg = "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang";
      // A break the author may have meant as the way out: say why it is not one.
      if (has_break(loop.body)) msg += " (its break leaves only an inner loop or switch)";
      out.add(unit, loop.loc, msg);
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_loop_unbounded_rule() { return std::make_unique<LoopUnbounded>(); }
}  // namespace sc::lint
