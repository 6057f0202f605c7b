// spotlight-cutoff-angle: a spotlight's cosine compared with an angle. The Light
// casters chapter computes theta = dot(lightDir, normalize(-light.direction)), the
// cosine of the angle to the cone's axis, and compares it with cutOff, which the
// program sets to glm::cos(glm::radians(12.5f)). Comparing a cosine with an angle in
// degrees (12.5) or radians (radians(12.5), 0.218) or an angle (acos(...)) with the
// cosine cutOff puts the cone's edge somewhere else, or nowhere.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <functional>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// "light.cutOff", "theta": what an operand names, for the message.
std::string spelled(const Expr* e) {
  if (!e) return "";
  switch (e->kind) {
    case ExprKind::name: return e->text;
    case ExprKind::member: return spelled(e->args[0]) + "." + e->text;
    case ExprKind::literal: return e->text;
    case ExprKind::call: return e->text + "(...)";
    default: return "";
  }
}

enum class Kind { unknown, cosine, angle };

class SpotlightCutoffAngle : public Rule {
 public:
  const char* id() const override { return rule_id::kSpotlightCutoffAngle; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override {
    return "a spotlight's cosine (dot(), theta, cutOff) compared with an angle in degrees or radians, or the other way";
  }
  const char* help() const override {
    return "theta = dot(lightDir, normalize(-light.direction)) is the cosine of the angle between the fragment and "
           "the cone's axis; the chapters keep the cut-off as a cosine too (cutOff = cos(radians(12.5))), so the "
           "test is theta > light.cutOff. Compare cosines with cosines: cos(radians(12.5)), not 12.5, radians(12.5) "
           "or acos(theta).";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    const auto defs = local_definitions(*ast);
    // What a value is: a cosine (dot(), a cut-off uniform), an angle (degrees, radians(), acos()), or unknown.
    std::function<Kind(const Expr*, int)> kind = [&](const Expr* e, int depth) -> Kind {
      if (!e || depth > 8) return Kind::unknown;
      switch (e->kind) {
        case ExprKind::literal: {
          double v = 0;
          // No cosine exceeds 1: degrees (a cone's angle, at most a full turn; 500.0 is a threshold).
          return constant_value(e, v) && v > 1.0 && v <= 360.0 ? Kind::angle : Kind::unknown;
        }
        case ExprKind::call:
          // dot() of two directions; dot(colour, vec3(0.2126, 0.7152, 0.0722)) is a luminance.
          if (is_builtin_call(*e, "dot"))
            return e->args.size() == 2 && !e->args[0]->value && !e->args[1]->value ? Kind::cosine : Kind::unknown;
          if (is_builtin_call(*e, "cos")) return Kind::cosine;
          if (is_builtin_call(*e, "radians") || is_builtin_call(*e, "acos")) return Kind::angle;
          return Kind::unknown;
        case ExprKind::member: {
          const std::string m = lower(e->text);
          return m.find("cutoff") != std::string::npos ? Kind::cosine : Kind::unknown;
        }
        case ExprKind::name: {
          if (e->symbol && e->symbol->kind == SymbolKind::global) {
            const std::string n = lower(e->text);
            return n.find("cutoff") != std::string::npos ? Kind::cosine : Kind::unknown;
          }
          auto it = e->symbol ? defs.find(e->symbol->id) : defs.end();
          if (it == defs.end() || it->second.empty()) return Kind::unknown;
          Kind k = kind(it->second.front(), depth + 1);
          for (const Expr* d : it->second)
            if (kind(d, depth + 1) != k) return Kind::unknown;
          return k;
        }
        default:
          return Kind::unknown;
      }
    };
    walk_exprs(*ast, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (e.kind != ExprKind::binary || e.args.size() != 2) return true;
      if (e.op != Op::lt && e.op != Op::gt && e.op != Op::le && e.op != Op::ge && e.op != Op::sub) return true;
      const Kind a = kind(e.args[0], 0), b = kind(e.args[1], 0);
      if (a == Kind::unknown || b == Kind::unknown || a == b) return true;
      const Expr* cosine = a == Kind::cosine ? e.args[0] : e.args[1];
      const Expr* angle = a == Kind::angle ? e.args[0] : e.args[1];
      const std::string c = spelled(cosine), g = spelled(angle);
      const std::string verb = e.op == Op::sub ? "subtracted from" : "compared with";
      out.add(unit, e.loc,
              "'" + (c.empty() ? std::string("a cosine") : c) + "' is a cosine but is " + verb + " '" +
                  (g.empty() ? std::string("an angle") : g) +
                  "', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the "
                  "program), not degrees or radians",
              c);
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_spotlight_cutoff_angle_rule() { return std::make_unique<SpotlightCutoffAngle>(); }
}  // namespace sc::lint
