#include "lint/ast_util.h"

#include "lint/frontend/builtins.h"

namespace sc::lint {

namespace {

void walk_rec(const Expr* e, const ExprVisitor& visit, std::vector<const Expr*>& parents) {
  if (!e) return;
  if (!visit(*e, parents)) return;
  parents.push_back(e);
  for (const Expr* a : e->args) walk_rec(a, visit, parents);
  parents.pop_back();
}

void stmt_children(const Stmt& s, std::vector<const Stmt*>& out) {
  if (s.init) out.push_back(s.init);
  if (s.body) out.push_back(s.body);
  if (s.else_) out.push_back(s.else_);
  for (const Stmt* c : s.stmts) out.push_back(c);
}

}  // namespace

void walk_exprs(const Expr* root, const ExprVisitor& visit) {
  std::vector<const Expr*> parents;
  walk_rec(root, visit, parents);
}

std::vector<const Expr*> own_exprs(const Stmt& s) {
  std::vector<const Expr*> out;
  for (const VarInit& v : s.vars)
    if (v.init) out.push_back(v.init);
  // A while/for condition that declares a variable is s.init's initializer, which is s.expr too.
  if (s.expr && !(s.init && s.init->kind == StmtKind::declaration && s.kind == StmtKind::while_)) out.push_back(s.expr);
  if (s.step) out.push_back(s.step);
  return out;
}

void walk_stmts(const Stmt* root, const StmtVisitor& visit) {
  if (!root || !visit(*root)) return;
  std::vector<const Stmt*> children;
  stmt_children(*root, children);
  for (const Stmt* c : children) walk_stmts(c, visit);
}

void walk_stmts(const TranslationUnit& unit, const StmtVisitor& visit) {
  for (const FunctionDecl* f : unit.functions)
    if (f->body) walk_stmts(f->body, visit);
}

void walk_exprs(const Stmt* root, const ExprVisitor& visit) {
  walk_stmts(root, [&](const Stmt& s) {
    for (const Expr* e : own_exprs(s)) walk_exprs(e, visit);
    return true;
  });
}

void walk_exprs(const TranslationUnit& unit, const ExprVisitor& visit) {
  for (const GlobalDecl& d : unit.decls) {
    if (d.vars) walk_exprs(d.vars, visit);
    if (d.function && d.function->body) walk_exprs(d.function->body, visit);
  }
}

std::vector<const FunctionDecl*> function_definitions(const TranslationUnit& unit) {
  std::vector<const FunctionDecl*> out;
  for (const FunctionDecl* f : unit.functions)
    if (f->body) out.push_back(f);
  return out;
}

std::vector<const FunctionDecl*> call_targets(const TranslationUnit& unit, const Expr& call) {
  std::vector<const FunctionDecl*> out;
  if (call.kind != ExprKind::call || call.call != CallKind::user) return out;
  if (call.callee) {
    if (call.callee->definition) out.push_back(call.callee->definition);
    return out;
  }
  for (const FunctionDecl* f : unit.functions)
    if (f->body && f->name == call.text && f->params.size() == call.args.size()) out.push_back(f);
  return out;
}

std::vector<const FunctionDecl*> reachable_functions(const TranslationUnit& unit) {
  std::vector<const FunctionDecl*> out, todo;
  std::set<const FunctionDecl*> seen;
  for (const FunctionDecl* f : unit.functions)
    if (f->body && f->name == "main" && seen.insert(f).second) todo.push_back(f);
  while (!todo.empty()) {
    const FunctionDecl* f = todo.back();
    todo.pop_back();
    out.push_back(f);
    walk_exprs(f->body, [&](const Expr& e, const std::vector<const Expr*>&) {
      for (const FunctionDecl* g : call_targets(unit, e))
        if (seen.insert(g).second) todo.push_back(g);
      return true;
    });
  }
  return out;
}

std::vector<bool> written_arguments(const TranslationUnit& unit, const Expr& call) {
  std::vector<bool> out(call.args.size(), false);
  if (call.kind != ExprKind::call) return out;
  if (call.call == CallKind::builtin) {
    for (size_t i = 0; i < out.size(); ++i) out[i] = builtin_writes_argument(call.text, i, out.size());
    return out;
  }
  // Any overload the call may run: a parameter written by one of them counts.
  std::vector<const FunctionDecl*> targets = call_targets(unit, call);
  if (call.callee && targets.empty()) targets.push_back(call.callee);  // a prototype without a definition
  for (const FunctionDecl* f : targets)
    for (size_t i = 0; i < out.size() && i < f->params.size(); ++i) {
      Storage s = f->params[i]->qualifiers.storage;
      if (s == Storage::out || s == Storage::inout) out[i] = true;
    }
  return out;
}

const Expr* base_name(const Expr* e) {
  while (e) {
    switch (e->kind) {
      case ExprKind::name:
        return e;
      case ExprKind::index:
      case ExprKind::member:
      case ExprKind::swizzle:
        e = e->args.empty() ? nullptr : e->args[0];
        break;
      default:
        return nullptr;
    }
  }
  return nullptr;
}

const Symbol* base_symbol(const Expr* e) {
  const Expr* n = base_name(e);
  return n ? n->symbol : nullptr;
}

bool is_assignment(Op op) { return op >= Op::assign && op <= Op::or_assign; }

bool is_increment(Op op) { return op == Op::pre_inc || op == Op::pre_dec || op == Op::post_inc || op == Op::post_dec; }

bool is_builtin_call(const Expr& e, const char* name) {
  return e.kind == ExprKind::call && e.call == CallKind::builtin && e.text == name;
}

bool constant_value(const Expr* e, double& out) {
  if (!e || !e->value || e->value->v.empty()) return false;
  out = e->value->v[0];
  return true;
}

GlobalUse global_use(const TranslationUnit& unit) {
  GlobalUse use;
  // The global a reference stands for: a member of an anonymous block stands for its block.
  auto global_of = [](const Symbol* s) -> const Symbol* {
    if (!s) return nullptr;
    if (s->kind == SymbolKind::block_member) return s->block;
    return s->kind == SymbolKind::global ? s : nullptr;
  };
  auto add = [&](std::set<const Symbol*>& set, std::set<std::string>& names, const Symbol* s) {
    if (const Symbol* g = global_of(s)) {
      set.insert(g);
      names.insert(g->name);
    }
  };
  for (const FunctionDecl* f : reachable_functions(unit)) {
    std::set<const Expr*> targets;  // names that are only written: `x = ...`, `x.y = ...`, out arguments
    walk_exprs(f->body, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (e.kind == ExprKind::assign && !e.args.empty()) {
        if (const Expr* n = base_name(e.args[0])) {
          add(use.written, use.written_names, n->symbol);
          // `x += 1` reads x as well; a plain `x = ...` or `x.y = ...` does not.
          if (e.op == Op::assign) targets.insert(n);
        }
      } else if ((e.kind == ExprKind::unary || e.kind == ExprKind::postfix) && is_increment(e.op)) {
        if (const Expr* n = base_name(e.args.empty() ? nullptr : e.args[0])) add(use.written, use.written_names, n->symbol);
      } else if (e.kind == ExprKind::call) {
        std::vector<bool> writes = written_arguments(unit, e);
        for (size_t i = 0; i < writes.size(); ++i)
          if (writes[i])
            if (const Expr* n = base_name(e.args[i])) {
              add(use.written, use.written_names, n->symbol);
              targets.insert(n);
            }
      } else if (e.kind == ExprKind::name && !targets.count(&e)) {
        add(use.read, use.read_names, e.symbol);
      }
      return true;
    });
  }
  return use;
}

std::map<int, std::vector<const Expr*>> local_definitions(const TranslationUnit& unit) {
  std::map<int, std::vector<const Expr*>> defs;
  walk_stmts(unit, [&](const Stmt& s) {
    for (const VarInit& v : s.vars)
      if (v.init && v.symbol->kind == SymbolKind::local) defs[v.symbol->id].push_back(v.init);
    for (const Expr* root : own_exprs(s))
      walk_exprs(root, [&](const Expr& e, const std::vector<const Expr*>&) {
        if (e.kind == ExprKind::assign && e.op == Op::assign && e.args[0]->kind == ExprKind::name &&
            e.args[0]->symbol && e.args[0]->symbol->kind == SymbolKind::local)
          defs[e.args[0]->symbol->id].push_back(e.args[1]);
        return true;
      });
    return true;
  });
  return defs;
}

const Symbol* find_global(const TranslationUnit& unit, const std::string& name, std::initializer_list<Storage> storages) {
  for (const Symbol* s : unit.globals) {
    if (s->name != name || s->is_block()) continue;
    for (Storage st : storages)
      if (s->qualifiers.storage == st) return s;
  }
  return nullptr;
}

const Symbol* find_block(const TranslationUnit& unit, const std::string& block, std::initializer_list<Storage> storages) {
  for (const Symbol* s : unit.globals) {
    if (!s->is_block() || s->type.name != block) continue;
    for (Storage st : storages)
      if (s->qualifiers.storage == st) return s;
  }
  return nullptr;
}

bool any_expr(const Expr* e, const std::function<bool(const Expr&)>& pred) {
  bool found = false;
  walk_exprs(e, [&](const Expr& x, const std::vector<const Expr*>&) {
    if (found) return false;
    if (pred(x)) {
      found = true;
      return false;
    }
    return true;
  });
  return found;
}

bool same_expr(const Expr* a, const Expr* b) {
  if (!a || !b || a->kind != b->kind || a->op != b->op || a->text != b->text || a->symbol != b->symbol ||
      a->args.size() != b->args.size())
    return false;
  for (size_t i = 0; i < a->args.size(); ++i)
    if (!same_expr(a->args[i], b->args[i])) return false;
  return true;
}

std::string spelled_variable(const Expr* e) {
  if (!e) return "";
  if (e->kind == ExprKind::name) return e->text;
  if (e->kind != ExprKind::member) return "";
  const std::string base = spelled_variable(e->args[0]);
  return base.empty() ? "" : base + "." + e->text;
}

}  // namespace sc::lint
