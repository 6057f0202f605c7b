// reflect-light-direction: reflect(I, N) wants the incident vector, pointing towards the
// surface. The Phong code computes lightDir = normalize(lightPos - FragPos), which points the
// other way, and must call reflect(-lightDir, norm); forgetting the minus moves the highlight
// to the wrong side of the object. Judged by data flow, not names: the incident argument is
// a point the application gives (a uniform, or a member of one) minus the shaded point's
// position (an input of the stage), normalized or not, or the negation of a uniform direction
// (normalize(-light.direction)), directly or through a local every assignment of which is one.
// reflect(FragPos - lightPos, n), reflect(-lightDir, n) and reflect(light.direction, n) pass,
// and so do -reflect(lightDir, n), -1.0 * reflect(lightDir, n) and reflect(-LightDir, n) for a
// uniform LightDir the shader also dots with as it is (dot(N, LightDir), or dot(N, L) with
// L = normalize(LightDir): it points towards the light).
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

// What a value is made of when normalize(), a one-argument constructor or a swizzle is taken
// away: normalize(vec3(lightPosition).xyz) -> lightPosition.
const Expr* unwrapped(const Expr* e) {
  while (e && ((e->kind == ExprKind::call && e->args.size() == 1 &&
                (e->call == CallKind::constructor || (e->call == CallKind::builtin && e->text == "normalize"))) ||
               e->kind == ExprKind::swizzle))
    e = e->args[0];
  return e;
}

// The name an operand reads, through what unwrapped() skips, members and indexing:
// lights[1].position -> lights; a member of an anonymous block is its own name.
const Expr* root_name(const Expr* e) {
  while ((e = unwrapped(e)) && (e->kind == ExprKind::member || e->kind == ExprKind::index)) e = e->args[0];
  return e && e->kind == ExprKind::name ? e : nullptr;
}

// The variable an operand reads (an anonymous block's member stands for its block).
const Symbol* root(const Expr* e) {
  const Expr* n = root_name(e);
  const Symbol* s = n ? n->symbol : nullptr;
  return s && s->kind == SymbolKind::block_member ? s->block : s;
}

// How an operand names what it reads: "LightDir", "light.direction"; "" for anything else.
std::string spelled(const Expr* e) { return spelled_variable(unwrapped(e)); }

bool is_uniform(const Symbol* s) { return s && s->qualifiers.storage == Storage::uniform; }
bool is_stage_input(const Symbol* s) {
  return s && s->kind == SymbolKind::global && (s->qualifiers.storage == Storage::in || s->qualifiers.storage == Storage::varying);
}

// True when `parent` negates its operand `child`: -x, or x times a negative constant (-1.0 * x).
bool negates(const Expr& parent, const Expr* child) {
  if (parent.kind == ExprKind::unary && parent.op == Op::neg) return true;
  if (parent.kind != ExprKind::binary || parent.op != Op::mul || parent.args.size() != 2) return false;
  const Expr* other = parent.args[0] == child ? parent.args[1] : parent.args[0];
  if (!other->value || other->value->v.empty()) return false;
  return std::all_of(other->value->v.begin(), other->value->v.end(), [](double v) { return v < 0; });
}

// Where the direction starts, in the message: the fragment, or the vertex of a vertex stage.
const char* shaded_point(Stage stage) {
  if (stage == Stage::fragment) return "the fragment";
  return stage == Stage::compute ? "the shaded point" : "the vertex";
}

// What the incident argument of one reflect() turned out to be.
struct Incident {
  bool suspicious = false;
  std::string point;           // the uniform it points to: "lightPos", "light"
  const Expr* negated = nullptr;  // a uniform negated in place (reflect(-sunDir, n)): sunDir
};

class Checker {
 public:
  Checker(const StageUnit& unit, const TranslationUnit& ast, Findings& out)
      : unit_(unit), out_(out), defs_(local_definitions(ast)) {
    find_towards_light(ast);
  }

  void reflect(const Expr& e, const std::vector<const Expr*>& parents) {
    if (!is_builtin_call(e, "reflect") || e.args.size() != 2) return;
    if (!parents.empty() && negates(*parents.back(), &e)) return;  // -reflect(L, N) is reflect(-L, N)
    const Expr* arg = e.args[0];
    Incident in;
    in.suspicious = surface_to_point(arg, in);
    std::string name;
    if (arg->kind == ExprKind::name && arg->symbol && arg->symbol->kind == SymbolKind::local) {
      name = arg->text;
      auto it = defs_.find(arg->symbol->id);
      if (it != defs_.end() && !it->second.empty())
        in.suspicious = std::all_of(it->second.begin(), it->second.end(),
                                    [&](const Expr* d) { return surface_to_point(d, in); });
      in.negated = nullptr;  // the fix is to negate the local, not to edit its assignments
    }
    if (in.suspicious) report(e, name, in);
  }

 private:
  // Uniform directions the shader dots with as they are (dot(N, LightDir) for the diffuse term,
  // or through a local every assignment of which is the uniform: L = normalize(LightDir);
  // dot(N, L)): they point towards the light, so reflect(-LightDir, N) is right for them.
  void find_towards_light(const TranslationUnit& ast) {
    walk_exprs(ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (!is_builtin_call(e, "dot")) return true;
      for (const Expr* a : e.args) {
        if (is_uniform(root(a)) && !spelled(a).empty()) towards_light_.insert(spelled(a));
        const Expr* n = unwrapped(a);
        if (!n || n->kind != ExprKind::name || !n->symbol || n->symbol->kind != SymbolKind::local) continue;
        auto it = defs_.find(n->symbol->id);
        if (it == defs_.end() || it->second.empty()) continue;
        const std::string first = spelled(it->second[0]);
        const bool all_one = std::all_of(it->second.begin(), it->second.end(), [&](const Expr* d) {
          return is_uniform(root(d)) && spelled(d) == first;
        });
        if (all_one && !first.empty()) towards_light_.insert(first);
      }
      return true;
    });
  }

  // A point of the application minus the shaded point's position, or a negated uniform
  // direction; the uniform it names goes into `in`.
  bool surface_to_point(const Expr* e, Incident& in) const {
    while ((is_builtin_call(*e, "normalize") || (e->kind == ExprKind::call && e->call == CallKind::constructor)) &&
           e->args.size() == 1)
      e = e->args[0];
    if (e->kind == ExprKind::unary && e->op == Op::neg) {
      in.point = point_name(e->args[0]);
      in.negated = e->args[0];
      return is_uniform(root(e->args[0])) && !towards_light_.count(spelled(e->args[0]));
    }
    if (e->kind != ExprKind::binary || e->op != Op::sub) return false;
    const Symbol* a = root(e->args[0]);
    const Symbol* b = root(e->args[1]);
    in.point = point_name(e->args[0]);
    in.negated = nullptr;
    // The shaded point's position: an input of the stage, or a local taken from one.
    if (b && b->kind == SymbolKind::local) {
      auto it = defs_.find(b->id);
      if (it != defs_.end() && it->second.size() == 1) b = root(it->second[0]);
    }
    return is_uniform(a) && is_stage_input(b);
  }

  // The uniform's name as the message gives it: the variable (light for light.position), or
  // the member of an anonymous block (lightPos in uniform Lights { vec3 lightPos; }).
  static std::string point_name(const Expr* e) {
    const Expr* n = root_name(e);
    return n && n->symbol ? n->symbol->name : "";
  }

  void report(const Expr& call, const std::string& local, const Incident& in) {
    const std::string shown = local.empty() ? "the first argument" : "'" + local + "'";
    const std::string point = in.point.empty() ? "" : " '" + in.point + "'";
    // A minus to add, or, for a uniform negated in place, the minus to take away.
    std::string fix = "did you mean reflect(-" + (local.empty() ? std::string("...") : local) + ", ...)?";
    if (in.negated) {
      const std::string plain = spelled(in.negated);
      fix = plain.empty() ? "did you mean it without the minus?" : "did you mean reflect(" + plain + ", ...)?";
    }
    out_.add(unit_, call.loc,
             "reflect() expects the direction towards the surface, but " + shown + " points from " +
                 shaded_point(unit_.stage) + " to the uniform" + point + "; " + fix,
             local);
  }

  const StageUnit& unit_;
  Findings& out_;
  std::map<int, std::vector<const Expr*>> defs_;
  std::set<std::string> towards_light_;
};

class ReflectLightDirection : public Rule {
 public:
  const char* id() const override { return rule_id::kReflectLightDirection; }
  Severity default_severity() const override { return Severity::note; }
  const char* doc() const override {
    return "reflect() given a direction that points from the shaded point to a light (a uniform point minus the "
           "position, or a negated uniform direction) where it expects one towards the surface";
  }
  const char* help() const override {
    return "reflect(I, N) expects I to point from the light to the fragment. lightDir = normalize(lightPos - "
           "FragPos) points from the fragment to the light, so the specular term needs reflect(-lightDir, norm); "
           "without the minus the highlight appears on the wrong side.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    Checker checker(unit, *ast, out);
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>& parents) {
      checker.reflect(e, parents);
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_reflect_light_direction_rule() { return std::make_unique<ReflectLightDirection>(); }
}  // namespace sc::lint
