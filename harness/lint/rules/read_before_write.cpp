// read-before-write: a local variable (or an `out` parameter) read before anything is
// written to it has an undefined value. glslang never reports it; Mesa warns but
// ignores control flow. This check follows evaluation order through each function
// (right side of an assignment before its target, loop bodies in order) and treats
// any write on any path before the read as enough, so it misses some cases but does
// not flag `float x; if (c) x = 1.0; else x = 2.0; use(x);`. An out argument of a
// user function or a built-in (modf's second) is a write; an inout argument is a read when the
// callee reads its parameter before writing it. A read in a loop body under a condition that is
// false on the first iteration (`if (i > 0) s += h - prev; prev = h;`) waits for the end of
// the body: a write later in it came first.
#include <set>
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

// A for loop's counter: `for (int i = 0; ...; ++i)`, with the value it starts from.
struct Counter {
  int symbol = 0;
  const Expr* start = nullptr;
};

bool is_counter(const Expr* e, const Counter& c) {
  return e && e->kind == ExprKind::name && e->symbol && e->symbol->id == c.symbol;
}

// `a op b` where a == b (cmp 0) or a < b (cmp -1) or a > b (cmp 1).
bool compare(Op op, int cmp) {
  switch (op) {
    case Op::lt: return cmp < 0;
    case Op::gt: return cmp > 0;
    case Op::le: return cmp <= 0;
    case Op::ge: return cmp >= 0;
    case Op::eq: return cmp == 0;
    default: return cmp != 0;  // ne
  }
}

// What condition `e` is on the first iteration, where the counter equals its start: 1 true,
// 0 false, -1 unknown. i > 0, i != start and i == 3 are false there; i == 0 is true.
int at_start(const Expr* e, const Counter& c) {
  if (!e || !c.start) return -1;
  if (e->kind == ExprKind::unary && e->op == Op::log_not) {
    const int v = at_start(e->args[0], c);
    return v < 0 ? v : 1 - v;
  }
  if (e->kind != ExprKind::binary) return -1;
  if (e->op == Op::log_and || e->op == Op::log_or) {
    const int a = at_start(e->args[0], c), b = at_start(e->args[1], c);
    const int decisive = e->op == Op::log_and ? 0 : 1;  // one false part makes && false
    if (a == decisive || b == decisive) return decisive;
    return a == 1 - decisive && b == 1 - decisive ? 1 - decisive : -1;
  }
  if (e->op < Op::lt || e->op > Op::ne) return -1;
  for (int k = 0; k < 2; ++k) {
    if (!is_counter(e->args[k], c)) continue;
    const Expr* other = e->args[1 - k];
    int cmp;  // start compared with the other side
    double s, o;
    if (same_expr(other, c.start)) cmp = 0;
    else if (constant_value(c.start, s) && constant_value(other, o)) cmp = s < o ? -1 : s > o ? 1 : 0;
    else return -1;
    return compare(e->op, k == 0 ? cmp : -cmp);
  }
  return -1;
}

// The counter of a for loop whose init sets it and whose step moves it.
Counter counter_of(const Stmt& loop) {
  Counter c;
  const Stmt* init = loop.init;
  const Expr* step = loop.step;
  if (!init || !step) return c;
  if (init->kind == StmtKind::declaration && init->vars.size() == 1 && init->vars[0].init) {
    c = {init->vars[0].symbol->id, init->vars[0].init};
  } else if (init->expr && init->expr->kind == ExprKind::assign && init->expr->op == Op::assign &&
             init->expr->args[0]->kind == ExprKind::name && init->expr->args[0]->symbol) {
    c = {init->expr->args[0]->symbol->id, init->expr->args[1]};
  } else {
    return {};
  }
  const bool moves = !step->args.empty() && is_counter(step->args[0], c) &&
                     (is_increment(step->op) || step->op == Op::add_assign || step->op == Op::sub_assign);
  return moves ? c : Counter{};
}

class Walker {
 public:
  Walker(const StageUnit& unit, const TranslationUnit& ast, Findings& out, int depth = 0)
      : unit_(unit), ast_(ast), out_(out), depth_(depth) {}

  void function(const FunctionDecl& f) {
    for (const Symbol* p : f.params)
      if (p->qualifiers.storage == Storage::out) out_params_.insert(p->id);
    stmt(f.body);
  }

  // True when `f` reads its parameter `index` before anything writes it (an inout argument
  // then carries its undefined value in).
  bool reads_first(const FunctionDecl& f, size_t index) const {
    if (!f.body || depth_ > 8) return true;  // a prototype: assume it reads
    Walker probe(unit_, ast_, out_, depth_ + 1);
    probe.quiet_ = true;
    probe.out_params_.insert(f.params[index]->id);
    probe.stmt(f.body);
    return probe.reported_.count(f.params[index]->id) > 0;
  }

 private:
  // A loop being walked, and the reads in it that wait for its end (see the file comment).
  struct Loop {
    Counter counter;
    std::vector<std::pair<const Expr*, std::string>> pending;  // a name read, and who reads it
  };

  // Walks `s` where `loop`'s counter has left its start (a branch the first iteration skips).
  void after_first_iteration(const Stmt* s, Loop* loop) {
    deferring_.push_back(loop);
    stmt(s);
    deferring_.pop_back();
  }

  // The loop whose counter `cond` tests, with what it is on the first iteration; null if none.
  Loop* tested_loop(const Expr* cond, int& value) {
    for (Loop* l : loops_)
      if ((value = at_start(cond, l->counter)) >= 0) return l;
    return nullptr;
  }

  void if_stmt(const Stmt& s) {
    expr(s.expr);
    int first = -1;
    Loop* loop = tested_loop(s.expr, first);
    if (loop && first == 0) after_first_iteration(s.body, loop);
    else stmt(s.body);
    if (loop && first == 1) after_first_iteration(s.else_, loop);
    else stmt(s.else_);
  }

  void for_stmt(const Stmt& s) {
    stmt(s.init);
    expr(s.expr);
    Loop loop{counter_of(s), {}};
    loops_.push_back(&loop);
    stmt(s.body);
    expr(s.step);
    loops_.pop_back();
    // A deferred read was preceded by the body's writes of an earlier iteration.
    for (const auto& [name, reader] : loop.pending)
      if (!written_.count(name->symbol->id)) report(*name, reader);
  }

  void stmt(const Stmt* s) {
    if (!s) return;
    switch (s->kind) {
      case StmtKind::declaration:
        for (const VarInit& v : s->vars)
          if (v.init) {
            expr(v.init);
            written_.insert(v.symbol->id);
          }
        return;
      case StmtKind::while_:
        if (s->init) stmt(s->init);
        else expr(s->expr);
        stmt(s->body);
        return;
      case StmtKind::do_:
        stmt(s->body);
        expr(s->expr);
        return;
      case StmtKind::for_:
        for_stmt(*s);
        return;
      case StmtKind::if_:
        if_stmt(*s);
        return;
      default:
        expr(s->expr);
        stmt(s->body);
        stmt(s->else_);
        for (const Stmt* c : s->stmts) stmt(c);
        return;
    }
  }

  void expr(const Expr* e) {
    if (!e) return;
    switch (e->kind) {
      case ExprKind::name:
        read(*e);
        return;
      case ExprKind::assign:
        expr(e->args[1]);
        lvalue(e->args[0], e->op != Op::assign);
        return;
      case ExprKind::unary:
      case ExprKind::postfix:
        if (is_increment(e->op)) lvalue(e->args[0], true);
        else expr(e->args[0]);
        return;
      case ExprKind::call: {
        if (e->call == CallKind::method) return;  // a.length() reads no element
        std::vector<bool> writes = written_arguments(ast_, *e);
        for (size_t i = 0; i < e->args.size(); ++i) {
          const std::string reader = inout_reader(*e, i);
          if (writes[i]) lvalue(e->args[i], !reader.empty(), reader);
          else expr(e->args[i]);
        }
        return;
      }
      case ExprKind::ternary: {
        expr(e->args[0]);
        int first = -1;
        Loop* loop = tested_loop(e->args[0], first);
        for (int k = 1; k <= 2; ++k) {  // the first iteration skips the first arm when c is false then
          const bool skipped = loop && first == k - 1;
          if (skipped) deferring_.push_back(loop);
          expr(e->args[k]);
          if (skipped) deferring_.pop_back();
        }
        return;
      }
      default:
        for (const Expr* a : e->args) expr(a);
        return;
    }
  }

  bool tracked(const Symbol* s) const {
    return s && (s->kind == SymbolKind::local || out_params_.count(s->id));
  }

  // "f() reads its inout parameter 'x'" when argument `i` of `call` is one that a callee
  // reads before writing; "" otherwise.
  std::string inout_reader(const Expr& call, size_t i) const {
    if (call.call != CallKind::user) return "";
    std::vector<const FunctionDecl*> targets = call_targets(ast_, call);
    if (call.callee && targets.empty()) targets.push_back(call.callee);  // a prototype
    for (const FunctionDecl* f : targets) {
      if (i >= f->params.size() || f->params[i]->qualifiers.storage != Storage::inout) continue;
      if (reads_first(*f, i)) return f->name + "() reads its inout parameter '" + f->params[i]->name + "'";
    }
    return "";
  }

  void read(const Expr& name, const std::string& reader = "") {
    const Symbol* s = name.symbol;
    if (!tracked(s) || written_.count(s->id) || reported_.count(s->id)) return;
    if (!deferring_.empty()) {  // the first iteration skips it: judged at the loop's end
      deferring_.front()->pending.push_back({&name, reader});
      return;
    }
    report(name, reader);
  }

  void report(const Expr& name, const std::string& reader) {
    const Symbol* s = name.symbol;
    if (!reported_.insert(s->id).second || quiet_) return;
    const std::string by = reader.empty() ? "" : " (" + reader + ")";
    out_.add(unit_, name.loc,
             "'" + s->name + "' is read before anything is written to it" + by + ": its value is undefined", s->name);
  }

  // An assignment target: index expressions inside it are reads; the variable itself
  // is read too for compound assignments and ++/--, then counts as written (a write to
  // one component or member counts, to stay quiet about partial initialisation).
  void lvalue(const Expr* e, bool also_read, const std::string& reader = "") {
    if (!e) return;
    switch (e->kind) {
      case ExprKind::name:
        if (also_read) read(*e, reader);
        if (e->symbol) written_.insert(e->symbol->id);
        return;
      case ExprKind::index:
        expr(e->args[1]);
        lvalue(e->args[0], also_read, reader);
        return;
      case ExprKind::member:
      case ExprKind::swizzle:
        lvalue(e->args[0], also_read, reader);
        return;
      default:
        expr(e);
        return;
    }
  }

  const StageUnit& unit_;
  const TranslationUnit& ast_;
  Findings& out_;
  const int depth_;      // how many callees deep a probe is (reads_first)
  bool quiet_ = false;   // a probe: it records what it would report
  std::set<int> written_, reported_, out_params_;
  std::vector<Loop*> loops_;      // the for loops around the walk, outermost first
  std::vector<Loop*> deferring_;  // loops whose first iteration skips where the walk is
};

class ReadBeforeWrite : public Rule {
 public:
  const char* id() const override { return rule_id::kReadBeforeWrite; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a local variable or out parameter read before anything is written to it"; }
  const char* help() const override {
    return "The variable is read before any statement writes it, so its value is undefined (often 0 on one "
           "driver and garbage on another). Initialise it where it is declared.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    for (const FunctionDecl* f : function_definitions(*ast)) Walker(unit, *ast, out).function(*f);
  }
};

}  // namespace
std::unique_ptr<Rule> make_read_before_write_rule() { return std::make_unique<ReadBeforeWrite>(); }
}  // namespace sc::lint
