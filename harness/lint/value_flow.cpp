#include "lint/value_flow.h"

#include <vector>

#include "lint/ast_util.h"

namespace sc::lint {

void ValueFlow::function(const FunctionDecl& f) {
  State s;
  stmt(f.body, s);
}

void ValueFlow::hold(const Expr* condition, bool negated) {
  if (!condition) return;
  if (condition->kind == ExprKind::binary && condition->op == (negated ? Op::log_or : Op::log_and)) {
    for (const Expr* part : condition->args) hold(part, negated);
    return;
  }
  holding_.push_back({condition, negated});
}

namespace {
// True when running `s` always leaves the block: return, discard, break or continue.
bool always_exits(const Stmt* s) {
  if (!s) return false;
  switch (s->kind) {
    case StmtKind::return_: case StmtKind::discard: case StmtKind::break_: case StmtKind::continue_:
      return true;
    case StmtKind::compound:
      return !s->stmts.empty() && always_exits(s->stmts.back());
    case StmtKind::if_:
      return s->else_ && always_exits(s->body) && always_exits(s->else_);
    default:
      return false;
  }
}
}  // namespace

void ValueFlow::assign(const Expr* target, const std::string& value, State& s, bool whole) {
  const Expr* n = base_name(target);
  if (!n || !n->symbol || n->symbol->kind != SymbolKind::local) return;
  const int id = n->symbol->id;
  // A write to one component keeps what the others may hold.
  if (!whole && value.empty() && s.count(id)) return;
  s[id] = value;
}

void ValueFlow::expr(const Expr* e, State& s) {
  if (!e) return;
  switch (e->kind) {
    case ExprKind::assign: {
      expr(e->args[1], s);
      expr_in_target(e->args[0], s);
      const bool whole = e->args[0]->kind == ExprKind::name;
      assign(e->args[0], e->op == Op::assign ? value_of(e->args[1], s) : updated(*e, e->args[0], s), s, whole);
      return;
    }
    case ExprKind::unary:
    case ExprKind::postfix:
      expr(e->args[0], s);
      if (is_increment(e->op)) assign(e->args[0], updated(*e, e->args[0], s), s, true);
      return;
    case ExprKind::call: {
      for (const Expr* a : e->args) expr(a, s);
      at_call(*e, s);
      std::vector<bool> writes = written_arguments(ast_, *e);
      for (size_t i = 0; i < writes.size(); ++i)
        if (writes[i]) assign(e->args[i], "", s, true);  // an out argument: its value is the callee's
      return;
    }
    case ExprKind::ternary: {  // c ? a : b: c holds while a is evaluated, !c while b is
      expr(e->args[0], s);
      const size_t outer = holding_.size();
      hold(e->args[0]);
      expr(e->args[1], s);
      holding_.resize(outer);
      hold(e->args[0], true);
      expr(e->args[2], s);
      holding_.resize(outer);
      return;
    }
    default:
      for (const Expr* a : e->args) expr(a, s);
      return;
  }
}

void ValueFlow::expr_in_target(const Expr* e, State& s) {
  if (e && e->kind == ExprKind::index) expr(e->args[1], s);
  if (e && !e->args.empty() && e->kind != ExprKind::name) expr_in_target(e->args[0], s);
}

ValueFlow::State ValueFlow::merge(const State& a, const State& b) const {
  State m = a;
  for (const auto& [id, word] : b) m[id] = join(m[id], word);
  return m;
}

void ValueFlow::stmt(const Stmt* st, State& s) {
  if (!st) return;
  switch (st->kind) {
    case StmtKind::declaration:
      for (const VarInit& v : st->vars) {
        expr(v.init, s);
        if (v.symbol && v.symbol->kind == SymbolKind::local) s[v.symbol->id] = v.init ? value_of(v.init, s) : "";
      }
      return;
    case StmtKind::compound: {
      const size_t outer = holding_.size();
      for (const Stmt* c : st->stmts) {
        stmt(c, s);
        // if (cosTheta <= cutOff) return 0.0; -- what follows runs only when it is false.
        if (c->kind == StmtKind::if_ && !c->else_ && always_exits(c->body)) hold(c->expr, true);
      }
      holding_.resize(outer);
      return;
    }
    case StmtKind::if_: {
      expr(st->expr, s);
      State then_state = s, else_state = s;
      const size_t outer = holding_.size();
      hold(st->expr);
      stmt(st->body, then_state);
      holding_.resize(outer);
      // if (s <= 0.0) b = 0.0; else b = pow(s, e); -- the else branch runs only when it is false.
      hold(st->expr, true);
      stmt(st->else_, else_state);
      holding_.resize(outer);
      s = merge(then_state, else_state);
      return;
    }
    case StmtKind::for_:
    case StmtKind::while_:
    case StmtKind::do_: {
      if (st->kind == StmtKind::for_) stmt(st->init, s);
      for (int pass = 0; pass < 2; ++pass) {
        State body = s;
        if (st->kind == StmtKind::while_ && st->init) stmt(st->init, body);
        expr(st->expr, body);
        stmt(st->body, body);
        expr(st->step, body);
        s = merge(s, body);
      }
      return;
    }
    case StmtKind::switch_: {
      expr(st->expr, s);
      State body = s;
      for (const Stmt* c : st->stmts) stmt(c, body);
      s = merge(s, body);
      return;
    }
    default:
      expr(st->expr, s);
      return;
  }
}

}  // namespace sc::lint
