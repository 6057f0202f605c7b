// reflect-light-direction: reflect(I, N) wants the incident vector, pointing towards the
// surface. The Phong code computes lightDir = normalize(lightPos - FragPos), which points the
// other way, and must call reflect(-lightDir, norm); forgetting the minus moves the highlight
// to the wrong side of the object. Judged by data flow, not names: the incident argument is
// a point the application gives (a uniform, or a member of one) minus the fragment's position
// (an input of the stage), normalized or not, or the negation of a uniform direction
// (normalize(-light.direction)), directly or through a local every assignment of which is one.
// reflect(FragPos - lightPos, n), reflect(-lightDir, n) and reflect(light.direction, n) pass,
// and so do -reflect(lightDir, n) and reflect(-LightDir, n) for a uniform LightDir the shader
// also dots with as it is (dot(N, LightDir): it points towards the light).
#include <algorithm>
#include <set>
#include <string>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

// The variable an operand reads, through swizzles, members, indexing and one-argument constructors.
const Symbol* root(const Expr* e) {
  while (e) {
    if (e->kind == ExprKind::call && e->call == CallKind::constructor && e->args.size() == 1) e = e->args[0];
    else if (e->kind == ExprKind::call && e->call == CallKind::builtin && e->text == "normalize" && e->args.size() == 1)
      e = e->args[0];
    else if (e->kind == ExprKind::swizzle || e->kind == ExprKind::member || e->kind == ExprKind::index) e = e->args[0];
    else break;
  }
  if (!e || e->kind != ExprKind::name) return nullptr;
  const Symbol* s = e->symbol;
  if (s && s->kind == SymbolKind::block_member) s = s->block;
  return s;
}

// How an operand names what it reads, through swizzles, normalize() and one-argument
// constructors: "LightDir", "light.direction"; "" for anything else.
std::string spelled(const Expr* e) {
  while (e && ((e->kind == ExprKind::call && e->args.size() == 1 &&
                (e->call == CallKind::constructor || (e->call == CallKind::builtin && e->text == "normalize"))) ||
               e->kind == ExprKind::swizzle))
    e = e->args[0];
  return spelled_variable(e);
}

bool is_uniform(const Symbol* s) { return s && s->qualifiers.storage == Storage::uniform; }
bool is_stage_input(const Symbol* s) {
  return s && s->kind == SymbolKind::global && (s->qualifiers.storage == Storage::in || s->qualifiers.storage == Storage::varying);
}

class ReflectLightDirection : public Rule {
 public:
  const char* id() const override { return rule_id::kReflectLightDirection; }
  Severity default_severity() const override { return Severity::note; }
  const char* doc() const override {
    return "reflect() given the direction from the fragment to a light (uniform point minus the fragment's position) "
           "without negating it";
  }
  const char* help() const override {
    return "reflect(I, N) expects I to point from the light to the fragment. lightDir = normalize(lightPos - "
           "FragPos) points from the fragment to the light, so the specular term needs reflect(-lightDir, norm); "
           "without the minus the highlight appears on the wrong side.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    auto defs = local_definitions(*ast);
    // Uniform directions the shader dots with as they are (dot(N, LightDir) for the diffuse
    // term): they point towards the light, so reflect(-LightDir, N) is right for them.
    std::set<std::string> towards_light;
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (is_builtin_call(e, "dot"))
        for (const Expr* a : e.args)
          if (is_uniform(root(a)) && !spelled(a).empty()) towards_light.insert(spelled(a));
      return true;
    });
    // A point of the application minus the fragment's position, or a negated uniform direction;
    // the uniform it names in `from`.
    auto surface_to_point = [&](const Expr* e, const Symbol*& from) {
      while ((is_builtin_call(*e, "normalize") || (e->kind == ExprKind::call && e->call == CallKind::constructor)) &&
             e->args.size() == 1)
        e = e->args[0];
      if (e->kind == ExprKind::unary && e->op == Op::neg) {
        from = root(e->args[0]);
        return is_uniform(from) && !towards_light.count(spelled(e->args[0]));
      }
      if (e->kind != ExprKind::binary || e->op != Op::sub) return false;
      const Symbol* a = root(e->args[0]);
      const Symbol* b = root(e->args[1]);
      from = a;
      // The fragment's position: an input of the stage, or a local taken from one.
      if (b && b->kind == SymbolKind::local) {
        auto it = defs.find(b->id);
        if (it != defs.end() && it->second.size() == 1) b = root(it->second[0]);
      }
      return is_uniform(a) && is_stage_input(b);
    };
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>& parents) {
      if (!is_builtin_call(e, "reflect") || e.args.size() != 2) return true;
      // -reflect(L, N) is reflect(-L, N).
      if (!parents.empty() && parents.back()->kind == ExprKind::unary && parents.back()->op == Op::neg) return true;
      const Expr* incident = e.args[0];
      const Symbol* from = nullptr;
      bool suspicious = surface_to_point(incident, from);
      std::string name;
      if (incident->kind == ExprKind::name && incident->symbol && incident->symbol->kind == SymbolKind::local) {
        name = incident->text;
        auto it = defs.find(incident->symbol->id);
        if (it != defs.end() && !it->second.empty())
          suspicious = std::all_of(it->second.begin(), it->second.end(),
                                   [&](const Expr* d) { return surface_to_point(d, from); });
      }
      if (!suspicious) return true;
      std::string shown = name.empty() ? "the first argument" : "'" + name + "'";
      std::string point = from && !from->name.empty() ? " '" + from->name + "'" : "";
      out.add(unit, e.loc,
              "reflect() expects the direction towards the surface, but " + shown +
                  " points from the fragment to the uniform" + point + "; did you mean reflect(-" +
                  (name.empty() ? "..." : name) + ", ...)?",
              name);
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_reflect_light_direction_rule() { return std::make_unique<ReflectLightDirection>(); }
}  // namespace sc::lint
