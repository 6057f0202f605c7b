// normal-matrix: normals transform with the inverse transpose of the model matrix.
// mat3(model) * aNormal is right only while model has no non-uniform scale; with one,
// normals tilt and the diffuse and specular terms go wrong. A note: the case may be
// intentional (uniform scale only) and the fix costs a matrix inverse per vertex.
//
// Judged by data flow, not names: the model matrix is the matrix that takes the position
// input to the world (the factor next to vec4(aPos, 1.0) in what the shader computes), and
// the normal is another vertex input transformed by it as a direction (mat3(M) * v, or
// M * vec4(v, 0.0)). A view matrix (rigid) or a matrix that is already the normal matrix is
// not the model matrix, whatever it is called.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

bool inverts(const Expr* e) {
  return any_expr(e, [](const Expr& c) { return is_builtin_call(c, "inverse") || is_builtin_call(c, "transpose"); });
}

bool is_mat4(const Type& t) { return t.is_matrix() && t.cols == 4; }

bool is_vertex_input(const Symbol* s) {
  return s && s->kind == SymbolKind::global &&
         (s->qualifiers.storage == Storage::in || s->qualifiers.storage == Storage::attribute);
}

using Definitions = std::map<int, std::vector<const Expr*>>;

// Peels what keeps a direction a direction: normalize(v), -v.
const Expr* direction_core(const Expr* e) {
  while (e && ((is_builtin_call(*e, "normalize") && e->args.size() == 1) ||
               (e->kind == ExprKind::unary && e->op == Op::neg)))
    e = e->args[0];
  return e;
}

// The vertex input `e` is rooted at, directly or through locals every definition of which is
// (vec3 n = aNormal; n = normalize(n)): a local assigned from anything else is not followed.
const Symbol* traced_input(const Expr* e, const Definitions& defs, int depth = 0) {
  const Symbol* s = base_symbol(direction_core(e));
  if (is_vertex_input(s)) return s;
  if (!s || s->kind != SymbolKind::local || depth > 4) return nullptr;
  auto it = defs.find(s->id);
  if (it == defs.end()) return nullptr;
  const Symbol* found = nullptr;
  for (const Expr* d : it->second) {
    const Expr* core = direction_core(d);
    if (base_symbol(core) == s) continue;  // n = normalize(n): still what n was
    const Symbol* t = traced_input(d, defs, depth + 1);
    if (!t || (found && found != t)) return nullptr;
    found = t;
  }
  return found;
}

// vec4(v, w) with v rooted at a vertex input: that input, else null.
const Symbol* homogeneous_input(const Expr* e, double w, const Definitions& defs) {
  if (!e || e->kind != ExprKind::call || e->call != CallKind::constructor || e->type.rows != 4 || e->args.size() != 2)
    return nullptr;
  double c;
  if (!constant_value(e->args[1], c) || c != w) return nullptr;
  return traced_input(e->args[0], defs);
}

// The position input `e` holds as a point: vec4(aPos, 1.0), a vec4 input itself, or a local
// defined as one of those (vec4 p = vec4(aPos, 1.0); ... model * p).
const Symbol* position_input(const Expr* e, const Definitions& defs, int depth = 0) {
  if (!e || e->type.rows != 4 || depth > 4) return nullptr;
  if (const Symbol* p = homogeneous_input(e, 1.0, defs)) return p;
  const Symbol* s = base_symbol(e);
  if (is_vertex_input(s)) return s;
  if (!s || s->kind != SymbolKind::local || e->kind != ExprKind::name) return nullptr;
  auto it = defs.find(s->id);
  if (it == defs.end() || it->second.size() != 1) return nullptr;
  return position_input(it->second[0], defs, depth + 1);
}

// What names a matrix: its member chain when it is one (t.model and t.view of one block are two
// matrices), else the variable it is rooted at (models[i] is models). "" when neither.
std::string matrix_key(const Expr* m) {
  const Symbol* s = base_symbol(m);
  return s ? std::to_string(s->id) + ":" + spelled_variable(m) : "";
}

// The rightmost factor of a product: in ((P * V) * M) * p, the matrix applied first.
const Expr* applied_first(const Expr* e) {
  while (e && e->kind == ExprKind::binary && e->op == Op::mul) e = e->args[1];
  return e;
}

class NormalMatrix : public Rule {
 public:
  const char* id() const override { return rule_id::kNormalMatrix; }
  Severity default_severity() const override { return Severity::note; }
  const char* doc() const override { return "a normal transformed by mat3(model) instead of the inverse transpose"; }
  const char* help() const override {
    return "Normals must be transformed by transpose(inverse(mat3(model))). mat3(model) is only correct when the "
           "model matrix has no non-uniform scale; with one, the normals tilt and diffuse/specular shading is "
           "wrong. Compute the normal matrix on the CPU and pass it as a uniform, or use "
           "mat3(transpose(inverse(model))).";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    if (unit.stage != Stage::vertex) return;
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    const Definitions defs = local_definitions(*ast);
    // The model matrices and the position inputs: M and p of every M * vec4(p, 1.0).
    std::set<std::string> models;
    std::set<const Symbol*> positions;
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (e.kind != ExprKind::binary || e.op != Op::mul) return true;
      const Symbol* p = position_input(e.args[1], defs);
      if (!p) return true;
      positions.insert(p);
      const Expr* m = applied_first(e.args[0]);
      if (m && is_mat4(m->type) && !inverts(m) && !matrix_key(m).empty()) models.insert(matrix_key(m));
      return true;
    });
    if (models.empty()) return;
    const Judge judge{defs, models, positions, tangent_locals(*ast)};
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      check_expr(unit, judge, e, out);
      return true;
    });
  }

 private:
  struct Judge {
    const Definitions& defs;
    std::set<std::string> models;
    std::set<const Symbol*> positions, tangents;

    bool model_matrix(const Expr* m) const {
      const std::string key = matrix_key(applied_first(m));
      return is_mat4(m->type) && !inverts(m) && !key.empty() && models.count(key);
    }
    // mat3(model) itself, or a local mat3 whose one definition is that (mat3 nm = mat3(model)).
    bool model_mat3(const Expr* e) const {
      if (e->kind == ExprKind::name && e->symbol && e->symbol->kind == SymbolKind::local) {
        auto it = defs.find(e->symbol->id);
        return it != defs.end() && it->second.size() == 1 && model_mat3(it->second[0]);
      }
      return e->kind == ExprKind::call && e->call == CallKind::constructor && e->type.is_matrix() && e->type.cols == 3 &&
             e->type.rows == 3 && e->args.size() == 1 && model_matrix(e->args[0]);
    }
    // Another vertex input (or a local holding one), as a direction.
    const Symbol* direction_input(const Expr* v) const {
      const Symbol* s = traced_input(v, defs);
      return s && !positions.count(s) && v->type.rows == 3 ? s : nullptr;
    }
    // Tangents and bitangents transform with the model matrix, rightly: a direction that ends up
    // as the first or second column of mat3(T, B, N) is one of them.
    bool tangent(const Expr* transform) const {
      for (const Symbol* t : tangents) {
        auto it = defs.find(t->id);
        if (it == defs.end()) continue;
        for (const Expr* d : it->second)
          if (any_expr(d, [&](const Expr& x) { return &x == transform; })) return true;
      }
      return false;
    }
  };

  static std::set<const Symbol*> tangent_locals(const TranslationUnit& ast) {
    std::set<const Symbol*> out;
    walk_exprs(ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (e.kind == ExprKind::call && e.call == CallKind::constructor && e.type.is_matrix() && e.type.cols == 3 &&
          e.args.size() == 3)
        for (int i = 0; i < 2; ++i)
          if (const Symbol* t = base_symbol(e.args[i]); t && t->kind == SymbolKind::local) out.insert(t);
      return true;
    });
    return out;
  }

  // How the message names the direction: as the code spells it, with the input it holds when
  // that is another name ('n' (the vertex input 'aNormal')).
  static std::string named(const Expr* v, const Symbol* input) {
    std::string spelled = spelled_variable(direction_core(v));
    if (spelled.empty() || spelled == input->name) return "'" + input->name + "'";
    return "'" + spelled + "' (the vertex input '" + input->name + "')";
  }

  static void check_expr(const StageUnit& unit, const Judge& judge, const Expr& e, Findings& out) {
    static const char* kFix =
        ", which also places the positions: wrong for normals under non-uniform scale; use "
        "mat3(transpose(inverse(model))) or a normal-matrix uniform";
    if (e.kind != ExprKind::binary || e.op != Op::mul) return;
    // model * vec4(aNormal, 0.0)
    if (const Symbol* v = homogeneous_input(e.args[1], 0.0, judge.defs)) {
      if (!judge.positions.count(v) && judge.model_matrix(e.args[0]) && !judge.tangent(&e))
        out.add(unit, e.loc, named(e.args[1]->args[0], v) + " is transformed as a direction by the model matrix" + kFix,
                v->name);
      return;
    }
    // mat3(model) * aNormal, or through locals on either side
    const Expr* m = e.args[0];
    if (!judge.model_mat3(m)) return;
    const Symbol* v = judge.direction_input(e.args[1]);
    if (!v || judge.tangent(&e)) return;
    const std::string by =
        m->kind == ExprKind::name ? "'" + m->text + "', mat3() of the model matrix" : "mat3() of the model matrix";
    out.add(unit, m->loc, named(e.args[1], v) + " is transformed by " + by + kFix, v->name);
  }
};

}  // namespace
std::unique_ptr<Rule> make_normal_matrix_rule() { return std::make_unique<NormalMatrix>(); }
}  // namespace sc::lint
