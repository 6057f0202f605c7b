// unnormalized-direction: dot() and reflect() give the cosine and the mirror direction only
// for unit vectors. The Phong code normalizes everything it feeds them (norm =
// normalize(Normal), lightDir = normalize(lightPos - FragPos), halfwayDir = normalize(lightDir
// + viewDir)); leaving one out scales the diffuse or specular term by the vector's length:
// the light is as bright as it is far away, and interpolation shortens a normal between the
// vertices, which darkens the middle of each face.
//
// Judged by data flow, followed through the function's locals (and the members of local
// structs) in order (lint/value_flow.h): a value is a unit direction (normalize(), reflect() of
// unit vectors, faceforward), or not one by construction: the difference of two vec3 variables
// (a point minus a point: lightPos - FragPos), the sum or difference of two directions (a
// halfway vector), or, in a fragment shader, a vec3 input whose name says it is a normal or a
// direction (Normal, fs_in.lightDir, Normal.xyz), which interpolation shortens (not a flat
// one). It reports such an argument of dot(), or the normal of a reflect() (whose incident
// vector keeps its length in the reflection, reported where that meets a dot()), when the
// other argument is a direction too, so dot(color, luma weights), dot(d, d) and a uniform
// direction (the application may normalize it) are not judged, nor a dot() that projects onto
// a basis (the components of vec3(dot(v, t), dot(v, b), dot(v, n)), where the length is kept
// on purpose).
#include <cctype>
#include <set>
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"
#include "lint/value_flow.h"

namespace sc::lint {
namespace {

const char kUnit[] = "unit";  // the word for a value known to be unit length

bool is_vec3(const Expr* e) { return e && e->type.is_vector() && e->type.rows == 3 && e->type.is_floating(); }

bool says_direction(const std::string& name) {
  if (name == "N" || name == "L" || name == "V" || name == "H") return true;
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find("normal") != std::string::npos || lower.find("dir") != std::string::npos;
}

// A stage input (a global `in`, a member of an input block, or of an anonymous one).
bool is_input(const Symbol* s) {
  if (!s) return false;
  if (s->kind == SymbolKind::block_member && s->block) s = s->block;
  return s->kind == SymbolKind::global && (s->qualifiers.storage == Storage::in || s->qualifiers.storage == Storage::varying);
}

// A `flat` input, or a flat member of an input block: one vertex's value, not interpolated.
bool is_flat(const Expr* e, const Symbol* s) {
  auto flat = [](const Qualifiers& q) { return q.interpolation == Interpolation::flat; };
  if (!s) return false;
  if (flat(s->qualifiers)) return true;  // also a member of an anonymous block: it has the member's
  if (e->kind != ExprKind::member || e->args.empty()) return false;
  const StructInfo* block = e->args[0]->type.fields;
  return block && e->field >= 0 && e->field < static_cast<int>(block->fields.size()) &&
         flat(block->fields[e->field].qualifiers);
}

// v.xyz of a vec3: the vector itself.
bool is_whole_swizzle(const Expr* e) {
  return e && e->kind == ExprKind::swizzle && is_vec3(e) && is_vec3(e->args[0]) && e->swizzle == std::vector<int>{0, 1, 2};
}

// A variable (or a member, component or element of one): what a point or a direction is held in.
bool is_variable(const Expr* e) {
  while (e && (e->kind == ExprKind::member || e->kind == ExprKind::swizzle || e->kind == ExprKind::index)) e = e->args[0];
  return e && e->kind == ExprKind::name && e->symbol;
}

// dot() calls that project a vector onto a basis rather than take a cosine: the components of
// a constructor (vec3(dot(v, t), dot(v, b), dot(v, n)): into tangent space) or of an assignment
// to one component (v.x = dot(m[0], p)). The vector keeps its length there on purpose.
std::set<const Expr*> projections(const TranslationUnit& ast) {
  std::set<const Expr*> out;
  walk_exprs(ast, [&](const Expr& e, const std::vector<const Expr*>& parents) {
    if (!is_builtin_call(e, "dot") || parents.empty()) return true;
    const Expr* p = parents.back();
    if (p->kind == ExprKind::call && p->call == CallKind::constructor && p->args.size() > 1) out.insert(&e);
    if (p->kind == ExprKind::assign && p->args.size() == 2 && p->args[1] == &e &&
        (p->args[0]->kind == ExprKind::swizzle || p->args[0]->kind == ExprKind::index))
      out.insert(&e);
    return true;
  });
  return out;
}

class Walker : public ValueFlow {
 public:
  Walker(const StageUnit& unit, const TranslationUnit& ast, const std::set<const Expr*>& projections, Findings& out)
      : ValueFlow(ast), unit_(unit), projections_(projections), out_(out) {}

 private:
  // kUnit, a phrase saying why the value is not unit length, or "" when nothing is known.
  std::string value_of(const Expr* e, const State& s) const override { return word(e, s, 0); }

  std::string word(const Expr* e, const State& s, int depth) const {
    if (!e || depth > 32 || e->value) return "";
    switch (e->kind) {
      case ExprKind::name: {
        const Symbol* sym = e->symbol;
        if (!sym) return "";
        std::string w;
        return held(e, s, w) ? w : interpolated(e, sym);
      }
      case ExprKind::member: {  // a member of a local (t.dir), else of an input block
        std::string w;
        return held(e, s, w) ? w : interpolated(e, base_symbol(e));
      }
      case ExprKind::unary:
        return e->op == Op::neg || e->op == Op::plus ? word(e->args[0], s, depth + 1) : "";
      case ExprKind::swizzle:  // Normal.xyz is Normal
        return is_whole_swizzle(e) ? word(e->args[0], s, depth + 1) : "";
      case ExprKind::binary:
        if (e->op == Op::add || e->op == Op::sub) return combined(e->op, e->args[0], e->args[1], s, depth);
        return "";
      case ExprKind::ternary:
        return join(word(e->args[1], s, depth + 1), word(e->args[2], s, depth + 1));
      case ExprKind::call:
        if (e->call == CallKind::constructor && e->args.size() == 1 && is_vec3(e) && is_vec3(e->args[0]))
          return word(e->args[0], s, depth + 1);
        if (e->call != CallKind::builtin) return "";
        if (e->text == "normalize") return kUnit;
        if (e->text == "faceforward" && !e->args.empty()) return word(e->args[0], s, depth + 1);
        if (e->text == "reflect" && e->args.size() == 2) {
          // A non-unit normal is reported at the reflect(); a non-unit incident vector only where
          // the reflection meets a dot(): a cube-map lookup needs no unit vector.
          if (word(e->args[1], s, depth + 1) != kUnit) return "";
          const std::string incident = word(e->args[0], s, depth + 1);
          return incident.empty() || incident == kUnit ? incident : "the reflection of " + incident;
        }
        return "";
      default:
        return "";
    }
  }

  // A fragment shader's vec3 input named as a normal or a direction: interpolation shortens it
  // (not a flat one: it is one vertex's value, as long as that was).
  std::string interpolated(const Expr* e, const Symbol* sym) const {
    if (unit_.stage != Stage::fragment || !is_vec3(e) || !is_input(sym) || is_flat(e, sym)) return "";
    const std::string& name = e->kind == ExprKind::member ? e->text : sym->name;
    if (!says_direction(name)) return "";
    return "an interpolated input: interpolation between the vertices shortens it";
  }

  std::string combined(Op op, const Expr* a, const Expr* b, const State& s, int depth) const {
    if (!is_vec3(a) || !is_vec3(b)) return "";
    const std::string wa = word(a, s, depth + 1), wb = word(b, s, depth + 1);
    if (!wa.empty() && !wb.empty()) return op == Op::add ? "a sum of two directions, up to 2 long" : "a difference of two directions";
    if (op == Op::sub && is_variable(a) && is_variable(b)) return "a difference of two points, as long as their distance";
    return "";
  }

  std::string updated(const Expr& update, const Expr* target, const State& s) const override {
    if (update.op == Op::add_assign || update.op == Op::sub_assign)
      return combined(update.op == Op::add_assign ? Op::add : Op::sub, target, update.args[1], s, 0);
    return "";
  }

  // A value that may not be unit length wins over a unit one, which wins over nothing known.
  std::string join(const std::string& a, const std::string& b) const override {
    if (!a.empty() && a != kUnit) return a;
    if (!b.empty() && b != kUnit) return b;
    return a.empty() ? b : a;
  }

  void at_call(const Expr& e, const State& s) override {
    const bool dot = is_builtin_call(e, "dot"), reflect = is_builtin_call(e, "reflect");
    if ((!dot && !reflect) || e.args.size() != 2 || e.value || same_expr(e.args[0], e.args[1])) return;
    if (projections_.count(&e)) return;
    const std::string w0 = value_of(e.args[0], s), w1 = value_of(e.args[1], s);
    if (w0.empty() || w1.empty()) return;  // the other argument is not known to be a direction
    if (dot && w0 != kUnit) report(e, e.args[0], w0);
    if (w1 != kUnit) report(e, e.args[1], w1);  // reflect(I, N): N
  }

  void report(const Expr& call, const Expr* arg, const std::string& why) {
    if (!is_vec3(arg) || !reported_.insert({arg->begin.line, arg->begin.column}).second) return;
    // A variable once, where it is first used: its other uses have the same cause and fix.
    if (arg->kind == ExprKind::name && arg->symbol && !reported_symbols_.insert(arg->symbol).second) return;
    const std::string name = is_whole_swizzle(arg) && !spelled_variable(arg->args[0]).empty()
                                 ? spelled_variable(arg->args[0]) + "." + arg->text  // 'Normal.xyz'
                                 : spelled_variable(arg);
    const bool named = !name.empty();
    const std::string shown = named ? "'" + name + "'" : "a vector";
    const char* what = call.text == "dot" ? "the cosine dot() gives is scaled by its length"
                                          : "the direction reflect() gives is wrong";
    out_.add(unit_, arg->begin,
             call.text + "() of " + shown + ", which may not be unit length: it is " + why + "; " + what +
                 ". Normalize it: normalize(" + (named ? name : "...") + ")",
             named ? name : "");
    // A difference or a sum of vectors is a note: in public code it is often kept at its length on
    // purpose (a falloff, a projection, a signed distance); an interpolated normal almost never is
    // (docs/LINT.md, the hand-checked precision by kind).
    if (why.find("interpolated input") == std::string::npos) out_.demote_last_to_note();
  }

  const StageUnit& unit_;
  const std::set<const Expr*>& projections_;
  Findings& out_;
  std::set<std::pair<int, int>> reported_;
  std::set<const Symbol*> reported_symbols_;
};

class UnnormalizedDirection : public Rule {
 public:
  const char* id() const override { return rule_id::kUnnormalizedDirection; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override {
    return "dot() or reflect() of a direction that may not be unit length: an interpolated normal (a warning), a "
           "point minus a point or a halfway sum (a note) that nothing normalizes";
  }
  const char* help() const override {
    return "dot(a, b) is the cosine of the angle only when a and b are unit vectors, and reflect(I, N) needs a unit "
           "N. lightPos - FragPos has the light's distance as its length, an interpolated normal is shorter than 1 "
           "between the vertices, and lightDir + viewDir is up to 2 long: normalize each before the dot product, "
           "e.g. vec3 lightDir = normalize(lightPos - FragPos).";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    const std::set<const Expr*> skip = projections(*ast);
    for (const FunctionDecl* f : function_definitions(*ast)) Walker(unit, *ast, skip, out).function(*f);
  }
};

}  // namespace
std::unique_ptr<Rule> make_unnormalized_direction_rule() { return std::make_unique<UnnormalizedDirection>(); }
}  // namespace sc::lint
