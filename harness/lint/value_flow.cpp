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

namespace {
// The slot a member chain of a local names: t.a.b -> {t, "a.b"}. False for anything else.
bool chain_slot(const Expr* e, ValueFlow::Slot& slot) {
  if (!e) return false;
  if (e->kind == ExprKind::name) {
    if (!e->symbol || e->symbol->kind != SymbolKind::local) return false;
    slot = {e->symbol->id, ""};
    return true;
  }
  if (e->kind != ExprKind::member || !chain_slot(e->args[0], slot)) return false;
  slot.second += (slot.second.empty() ? "" : ".") + e->text;
  return true;
}

// The slot of one component of a chain's vector: v.y -> {v, "#1"}, t.n.x -> {t, "n#0"}.
ValueFlow::Slot component(ValueFlow::Slot chain, int c) {
  chain.second += "#" + std::to_string(c);
  return chain;
}

// The slots an l-value writes whole: the chain (t.a), or the components of its swizzle (v.xy
// writes v's x and y); false with `part` set where it writes part of the chain below an index
// (terms[0], lights[i].dir: of terms, lights). False when `e` is not rooted at a local.
bool written_slots(const Expr* e, std::vector<ValueFlow::Slot>& slots, ValueFlow::Slot& part) {
  ValueFlow::Slot chain;
  if (chain_slot(e, chain)) {
    slots = {chain};
    return true;
  }
  if (e && e->kind == ExprKind::swizzle && chain_slot(e->args[0], chain)) {
    for (int c : e->swizzle) slots.push_back(component(chain, c));
    return true;
  }
  slots.clear();
  while (e && (e->kind == ExprKind::swizzle || e->kind == ExprKind::index || e->kind == ExprKind::member)) {
    e = e->args[0];
    if (chain_slot(e, part)) return false;
  }
  part = {-1, ""};
  return false;
}

// The word of `slot`, or of the nearest enclosing member or variable that has one.
const std::string* lookup(const ValueFlow::State& s, ValueFlow::Slot slot) {
  for (;;) {
    auto it = s.find(slot);
    if (it != s.end()) return &it->second;
    if (slot.second.empty()) return nullptr;
    const size_t cut = slot.second.find_last_of(".#");
    slot.second.resize(cut == std::string::npos ? 0 : cut);
  }
}

std::string word_at(const ValueFlow::State& s, const ValueFlow::Slot& slot) {
  const std::string* w = lookup(s, slot);
  return w ? *w : "";
}

// Forgets what is known below `slot` (its members and components): it is written whole.
void erase_below(ValueFlow::State& s, const ValueFlow::Slot& slot) {
  for (const char* sep : {".", "#"}) {
    const std::string prefix = slot.second.empty() ? "" : slot.second + sep;
    for (auto it = s.lower_bound({slot.first, prefix});
         it != s.end() && it->first.first == slot.first && it->first.second.compare(0, prefix.size(), prefix) == 0;)
      it = s.erase(it);
  }
}
}  // namespace

bool ValueFlow::held(const Expr* e, const State& s, std::string& word) const {
  Slot chain;
  if (e && e->kind == ExprKind::swizzle && chain_slot(e->args[0], chain)) {  // v.y: its components
    word.clear();
    for (int c : e->swizzle) word = join(word, word_at(s, component(chain, c)));
    return true;
  }
  if (!chain_slot(e, chain)) return false;
  // Read whole: what the chain holds, joined with what any of its components was given since.
  word = word_at(s, chain);
  const std::string prefix = chain.second + "#";
  for (auto it = s.lower_bound({chain.first, prefix});
       it != s.end() && it->first.first == chain.first && it->first.second.compare(0, prefix.size(), prefix) == 0; ++it)
    word = join(word, it->second);
  return true;
}

void ValueFlow::assign(const Expr* target, const std::string& value, State& s) {
  std::vector<Slot> slots;
  Slot part;
  if (written_slots(target, slots, part)) {
    for (const Slot& slot : slots) write(slot, true, value, s);
  } else if (part.first >= 0) {
    write(part, false, value, s);
  }
}

void ValueFlow::write(const Slot& slot, bool whole, const std::string& value, State& s) {
  if (!whole) {
    // A write to one element keeps what the others may hold.
    const std::string* before = lookup(s, slot);
    if (value.empty() && before && !before->empty()) return;
    s[slot] = value;
    return;
  }
  erase_below(s, slot);
  s[slot] = value;
}

void ValueFlow::expr(const Expr* e, State& s) {
  if (!e) return;
  switch (e->kind) {
    case ExprKind::assign: {
      expr(e->args[1], s);
      expr_in_target(e->args[0], s);
      assign(e->args[0], e->op == Op::assign ? value_of(e->args[1], s) : updated(*e, e->args[0], s), s);
      return;
    }
    case ExprKind::unary:
    case ExprKind::postfix:
      expr(e->args[0], s);
      if (is_increment(e->op)) assign(e->args[0], updated(*e, e->args[0], s), s);
      return;
    case ExprKind::call: {
      for (const Expr* a : e->args) expr(a, s);
      at_call(*e, s);
      std::vector<bool> writes = written_arguments(ast_, *e);
      for (size_t i = 0; i < writes.size(); ++i)
        if (writes[i]) assign(e->args[i], "", s);  // an out argument: its value is the callee's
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
      if (e->kind == ExprKind::binary) at_binary(*e, s);
      return;
  }
}

void ValueFlow::expr_in_target(const Expr* e, State& s) {
  if (e && e->kind == ExprKind::index) expr(e->args[1], s);
  if (e && !e->args.empty() && e->kind != ExprKind::name) expr_in_target(e->args[0], s);
}

ValueFlow::State ValueFlow::merge(const State& a, const State& b) const {
  // A slot one side has and the other does not is joined with what the other side's enclosing
  // variable holds: t.spec set in one branch, t set whole in the other.
  State m;
  for (const State* side : {&a, &b})
    for (const auto& entry : *side) m[entry.first] = join(word_at(a, entry.first), word_at(b, entry.first));
  return m;
}

void ValueFlow::stmt(const Stmt* st, State& s) {
  if (!st) return;
  switch (st->kind) {
    case StmtKind::declaration:
      for (const VarInit& v : st->vars) {
        expr(v.init, s);
        if (v.symbol && v.symbol->kind == SymbolKind::local)
          write({v.symbol->id, ""}, true, v.init ? value_of(v.init, s) : "", s);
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
