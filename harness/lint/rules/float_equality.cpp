// float-equality: == and != on floating-point values that are results of arithmetic, which
// are almost never exactly equal to what they are compared with: a sum, a product, a length,
// a dot product, a local assigned one of those. Comparing an input, a uniform, a texel or a
// constant with a constant (`if (mode == 1.0)`, `alpha == 0.0`, `depth != -1.0`) is how
// shaders test flags, keys and sentinels, whose values are exact: not reported; nor is a
// local compared with a constant it is also assigned (a "was it set" test). A local is computed
// when any write to it is: an assignment of arithmetic, an update (t *= 3.0), or a write to a
// component the comparison reads (h.x = uv.x * 3.0; h.x == 1.0, not h.y == 1.0).
#include <map>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

// One write to a local: an initializer or `=` (value), or an update that is arithmetic by
// itself (`t *= 3.0`, `t++`: arithmetic); to the whole variable or to part of it (h.x = ...,
// a[i] = ...: part).
struct Def {
  const Expr* value = nullptr;
  bool arithmetic = false;
  const Expr* part = nullptr;  // the swizzle or index written, null for the whole variable
};

// The part of a local `e` selects: the swizzle or index right above the local's name, with
// the local's symbol id; null (and -1) when `e` is not one. h.x -> (h, .x); m[1].y -> (m, [1]).
const Expr* local_part(const Expr* e, int& id) {
  id = -1;
  const Expr* part = nullptr;
  while (e && (e->kind == ExprKind::swizzle || e->kind == ExprKind::index)) {
    part = e;
    e = e->args[0];
  }
  if (!part || !e || e->kind != ExprKind::name || !e->symbol || e->symbol->kind != SymbolKind::local) return nullptr;
  id = e->symbol->id;
  return part;
}

// True when two parts may share a component: .xy and .y do, .x and .z do not; an index may be any.
bool overlap(const Expr* a, const Expr* b) {
  if (!a || !b || a->kind != ExprKind::swizzle || b->kind != ExprKind::swizzle) return true;
  for (int c : a->swizzle)
    for (int d : b->swizzle)
      if (c == d) return true;
  return false;
}

// Every write to each local (by symbol id), whole or in part, in source order.
std::map<int, std::vector<Def>> definitions(const TranslationUnit& unit) {
  std::map<int, std::vector<Def>> defs;
  auto local = [](const Expr* e) {
    return e && e->kind == ExprKind::name && e->symbol && e->symbol->kind == SymbolKind::local ? e->symbol->id : -1;
  };
  auto add = [&](const Expr* target, Def d) {
    int id = local(target);
    if (id < 0) d.part = local_part(target, id);
    if (id >= 0) defs[id].push_back(d);
  };
  walk_stmts(unit, [&](const Stmt& s) {
    for (const VarInit& v : s.vars)
      if (v.init && v.symbol->kind == SymbolKind::local) defs[v.symbol->id].push_back({v.init});
    for (const Expr* root : own_exprs(s))
      walk_exprs(root, [&](const Expr& e, const std::vector<const Expr*>&) {
        const bool update = e.op == Op::add_assign || e.op == Op::sub_assign || e.op == Op::mul_assign ||
                            e.op == Op::div_assign || is_increment(e.op);
        if (e.kind == ExprKind::assign && e.op == Op::assign) add(e.args[0], {e.args[1]});
        else if ((e.kind == ExprKind::assign || e.kind == ExprKind::unary || e.kind == ExprKind::postfix) && update)
          add(e.args[0], {nullptr, true});
        return true;
      });
    return true;
  });
  return defs;
}

class Computed {
 public:
  explicit Computed(const TranslationUnit& unit) : defs_(definitions(unit)) {}

  // True when `e` is the result of floating-point arithmetic (not a constant, a variable
  // read as it came in, a texel, or a conversion of an integer).
  bool operator()(const Expr* e, int depth = 0) const {
    if (!e || e->value || depth > 16) return false;
    switch (e->kind) {
      case ExprKind::binary:
        return e->op == Op::add || e->op == Op::sub || e->op == Op::mul || e->op == Op::div;
      case ExprKind::unary:
        return e->op == Op::neg && (*this)(e->args[0], depth + 1);
      case ExprKind::call:
        if (e->call == CallKind::constructor) {
          for (const Expr* a : e->args)
            if ((*this)(a, depth + 1)) return true;
          return false;
        }
        if (e->call != CallKind::builtin) return false;  // a function of the shader may return flags
        // Texels, selections and roundings are exact where they come from.
        for (const char* exact : {"texture", "textureLod", "texelFetch", "textureOffset", "texture2D", "texture3D",
                                  "textureCube", "floor", "ceil", "round", "roundEven", "trunc", "sign", "step",
                                  "min", "max", "clamp", "abs", "float", "intBitsToFloat", "uintBitsToFloat"})
          if (e->text == exact) return false;
        return true;
      case ExprKind::swizzle:
      case ExprKind::index: {
        int id;
        if (const Expr* part = local_part(e, id)) return assigned_computed(id, part, depth);
        return (*this)(e->args[0], depth + 1);
      }
      case ExprKind::ternary:
        return (*this)(e->args[1], depth + 1) || (*this)(e->args[2], depth + 1);
      case ExprKind::name: {
        const Symbol* s = e->symbol;
        return s && s->kind == SymbolKind::local && assigned_computed(s->id, nullptr, depth);
      }
      default:
        return false;
    }
  }

  // True when `e` is (a component of) a local that is also given the constant `c` somewhere:
  // `vec3 p = vec3(0.0); ... if (p.x != 0.0)` asks whether a branch assigned it, which is exact.
  bool sentinel_test(const Expr* e, const Expr* c) const {
    double k;
    if (!constant_value(c, k)) return false;
    while (e && (e->kind == ExprKind::swizzle || e->kind == ExprKind::index)) e = e->args[0];
    if (!e || e->kind != ExprKind::name || !e->symbol || e->symbol->kind != SymbolKind::local) return false;
    auto it = defs_.find(e->symbol->id);
    if (it == defs_.end()) return false;
    for (const Def& d : it->second)
      if (d.value && d.value->value)
        for (double v : d.value->value->v)
          if (v == k) return true;
    return false;
  }

 private:
  // True when local `id`, read whole (part null) or in `part`, may hold a computed value: a
  // write to it or to an overlapping part is arithmetic (h.x = uv.x * 3.0; t *= 3.0).
  bool assigned_computed(int id, const Expr* part, int depth) const {
    auto it = defs_.find(id);
    if (it == defs_.end()) return false;
    for (const Def& d : it->second) {
      if (part && d.part && !overlap(part, d.part)) continue;
      if (d.arithmetic || (*this)(d.value, depth + 1)) return true;
    }
    return false;
  }

  std::map<int, std::vector<Def>> defs_;
};

class FloatEquality : public Rule {
 public:
  const char* id() const override { return rule_id::kFloatEquality; }
  // A note: 6 of 10 hand-checked findings on public shaders were right (docs/LINT.md); exact
  // tests of values that can only be 0 or 1 (a shadow sum / 8) look like arithmetic.
  Severity default_severity() const override { return Severity::note; }
  const char* doc() const override { return "== or != on the result of floating-point arithmetic (not on flags, keys or sentinels)"; }
  const char* help() const override {
    return "Computed floating-point values are rarely exactly equal to anything, and the result changes between "
           "drivers and precisions. Compare with a tolerance: abs(a - b) < 1e-5. Comparing an input, a uniform or "
           "a texel with a constant (a flag or a sentinel) is not reported.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    Computed computed(*ast);
    // The type an operand is compared as: after the implicit conversion (1 == x compares floats).
    auto floating = [](const Expr* e) {
      BaseType b = e->converted_to != BaseType::error ? e->converted_to : e->type.base;
      return b == BaseType::float_ || b == BaseType::double_;
    };
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (e.kind != ExprKind::binary || (e.op != Op::eq && e.op != Op::ne)) return true;
      if (!floating(e.args[0]) && !floating(e.args[1])) return true;
      if (!computed(e.args[0]) && !computed(e.args[1])) return true;
      if (computed.sentinel_test(e.args[0], e.args[1]) || computed.sentinel_test(e.args[1], e.args[0])) return true;
      out.add(unit, e.loc,
              std::string("floating-point comparison with '") + op_text(e.op) +
                  "' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. "
                  "abs(a - b) < 1e-5");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_float_equality_rule() { return std::make_unique<FloatEquality>(); }
}  // namespace sc::lint
