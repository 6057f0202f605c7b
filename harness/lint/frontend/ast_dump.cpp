#include "lint/frontend/ast_dump.h"

#include <cstdio>

namespace sc::lint {

namespace {

std::string at(Loc l) { return " @" + std::to_string(l.line) + ":" + std::to_string(l.column); }

std::string value_text(const Constant& c) {
  std::string s;
  for (size_t i = 0; i < c.v.size(); ++i) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", c.v[i]);
    s += (i ? " " : "") + std::string(c.base == BaseType::bool_ ? (c.v[i] != 0 ? "true" : "false") : buf);
  }
  return c.v.size() == 1 ? s : "(" + s + ")";
}

const char* kind_name(ExprKind k) {
  switch (k) {
    case ExprKind::error: return "error";
    case ExprKind::literal: return "literal";
    case ExprKind::name: return "name";
    case ExprKind::unary: return "unary";
    case ExprKind::postfix: return "postfix";
    case ExprKind::binary: return "binary";
    case ExprKind::assign: return "assign";
    case ExprKind::ternary: return "ternary";
    case ExprKind::call: return "call";
    case ExprKind::index: return "index";
    case ExprKind::member: return "member";
    case ExprKind::swizzle: return "swizzle";
    case ExprKind::comma: return "comma";
    case ExprKind::init_list: return "init_list";
  }
  return "?";
}

const char* call_name(CallKind k) {
  switch (k) {
    case CallKind::unresolved: return "unresolved";
    case CallKind::user: return "user";
    case CallKind::builtin: return "builtin";
    case CallKind::constructor: return "constructor";
    case CallKind::method: return "method";
  }
  return "?";
}

const char* stmt_name(StmtKind k) {
  switch (k) {
    case StmtKind::error: return "error";
    case StmtKind::empty: return "empty";
    case StmtKind::compound: return "compound";
    case StmtKind::declaration: return "declaration";
    case StmtKind::expression: return "expression";
    case StmtKind::if_: return "if";
    case StmtKind::switch_: return "switch";
    case StmtKind::case_: return "case";
    case StmtKind::default_: return "default";
    case StmtKind::while_: return "while";
    case StmtKind::do_: return "do";
    case StmtKind::for_: return "for";
    case StmtKind::break_: return "break";
    case StmtKind::continue_: return "continue";
    case StmtKind::return_: return "return";
    case StmtKind::discard: return "discard";
  }
  return "?";
}

const char* symbol_kind(SymbolKind k) {
  switch (k) {
    case SymbolKind::global: return "global";
    case SymbolKind::local: return "local";
    case SymbolKind::parameter: return "parameter";
    case SymbolKind::block_member: return "block_member";
    case SymbolKind::builtin: return "builtin";
  }
  return "?";
}

std::string pad(int n) { return std::string(static_cast<size_t>(n) * 2, ' '); }

std::string symbol_line(const Symbol& s) {
  std::string q;
  for (const std::string& w : s.qualifiers.words) q += w + " ";
  if (s.qualifiers.storage != Storage::none) q += std::string(storage_name(s.qualifiers.storage)) + " ";
  return std::string(symbol_kind(s.kind)) + " " + q + type_name(s.type) + " " + s.name + at(s.loc);
}

void dump_stmt(const Stmt* s, int indent, std::string& out) {
  if (!s) {
    out += pad(indent) + "<none>\n";
    return;
  }
  out += pad(indent) + stmt_name(s->kind) + at(s->loc) + "\n";
  for (const VarInit& v : s->vars) {
    out += pad(indent + 1) + symbol_line(*v.symbol) + (v.init ? " =" : "") + "\n";
    if (v.init) out += dump_expr(*v.init, indent + 2);
  }
  if (s->init) dump_stmt(s->init, indent + 1, out);
  if (s->expr) out += dump_expr(*s->expr, indent + 1);
  if (s->step) out += dump_expr(*s->step, indent + 1);
  if (s->body) dump_stmt(s->body, indent + 1, out);
  if (s->else_) {
    out += pad(indent) + "else\n";
    dump_stmt(s->else_, indent + 1, out);
  }
  for (const Stmt* c : s->stmts) dump_stmt(c, indent + 1, out);
}

}  // namespace

std::string dump_expr(const Expr& e, int indent) {
  std::string line = pad(indent) + kind_name(e.kind);
  if (e.op != Op::none) line += std::string(" ") + op_text(e.op);
  if (e.kind == ExprKind::call) line += std::string(" ") + call_name(e.call);
  if (!e.text.empty()) line += " " + e.text;
  line += " : " + type_name(e.type) + at(e.loc);
  if (e.value) line += " = " + value_text(*e.value);
  if (e.converted_to != BaseType::error) line += std::string(" -> ") + base_name(e.converted_to);
  if (e.kind == ExprKind::name && !e.symbol) line += " (undeclared)";
  std::string out = line + "\n";
  for (const Expr* a : e.args)
    if (a) out += dump_expr(*a, indent + 1);
  return out;
}

std::string dump_tree(const SyntaxTree& tree) {
  std::string out;
  for (const GlobalDecl& d : tree.unit.decls) {
    if (d.function) {
      const FunctionDecl& f = *d.function;
      out += "function " + f.signature + " -> " + type_name(f.return_type) + at(f.loc) + (f.body ? "" : " (prototype)") +
             "\n";
      for (const Symbol* p : f.params) out += "  " + symbol_line(*p) + "\n";
      if (f.body) dump_stmt(f.body, 1, out);
    } else if (d.vars) {
      dump_stmt(d.vars, 0, out);
    } else {
      out += std::string(d.kind == GlobalDecl::Kind::type ? "type" : "other") + at(d.loc) + "\n";
    }
  }
  for (const Diagnostic& d : tree.diagnostics)
    out += "diagnostic " + std::to_string(d.line) + ":" + std::to_string(d.column) + " " + d.message + "\n";
  if (!tree.complete) out += "incomplete\n";
  return out;
}

}  // namespace sc::lint
