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
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/cube_inputs.h"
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
    case ExprKind::member:
    case ExprKind::swizzle: {
      const std::string base = spelled(e->args[0]);
      return base.empty() ? "" : base + "." + e->text;
    }
    case ExprKind::index: {  // lights[i].cutOff, not ".cutOff"
      const std::string base = spelled(e->args[0]), at = spelled(e->args[1]);
      return base.empty() ? "" : base + "[" + (at.empty() ? "..." : at) + "]";
    }
    case ExprKind::literal: return e->text;
    case ExprKind::call: return e->text + "(...)";
    default: return "";
  }
}

enum class Kind { unknown, cosine, angle };

// What a variable's or member's name says it holds, by its parts (lint/cube_inputs.h splits
// them): cosTheta and cosCutoff are cosines; a unit (coneDeg, cutOffRadians) makes an angle; a
// cut-off otherwise is the chapters' cosine (light.cutOff, spotCutoff). "angle" alone says
// nothing: cutoffAngle may be radians, and public code keeps cosines in angleOuterCone.
Kind named_kind(const std::string& name) {
  static const std::set<std::string> cosine = {"cos", "cosine"};
  static const std::set<std::string> unit = {"deg", "degree", "degrees", "rad", "radian", "radians"};
  const std::vector<std::string> parts = name_parts(name);
  auto has = [&](const std::set<std::string>& words) {
    return std::any_of(parts.begin(), parts.end(), [&](const std::string& p) { return words.count(p) > 0; });
  };
  if (has(cosine)) return Kind::cosine;
  if (has(unit)) return Kind::angle;
  if (has({"angle", "angles"})) return Kind::unknown;
  return lower(name).find("cutoff") != std::string::npos ? Kind::cosine : Kind::unknown;
}

// The initializers of file-scope variables (const float cutOff = 12.5;), by symbol id.
std::map<int, const Expr*> global_initializers(const TranslationUnit& unit) {
  std::map<int, const Expr*> out;
  for (const GlobalDecl& d : unit.decls)
    if (d.kind == GlobalDecl::Kind::variables && d.vars)
      for (const VarInit& v : d.vars->vars)
        if (v.symbol && v.init) out[v.symbol->id] = v.init;
  return out;
}

// dot(v, v) is a squared length (a distance test), not a cosine.
bool is_squared_length(const Expr& dot) { return dot.args.size() == 2 && same_expr(dot.args[0], dot.args[1]); }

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
    const auto inits = global_initializers(*ast);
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
            return e->args.size() == 2 && !e->args[0]->value && !e->args[1]->value && !is_squared_length(*e)
                       ? Kind::cosine
                       : Kind::unknown;
          if (is_builtin_call(*e, "cos")) return Kind::cosine;
          if (is_builtin_call(*e, "radians") || is_builtin_call(*e, "acos")) return Kind::angle;
          return Kind::unknown;
        case ExprKind::member:
          return named_kind(e->text);
        case ExprKind::name: {
          if (!e->symbol) return Kind::unknown;
          if (e->symbol->kind == SymbolKind::global) {
            // Its value first: const float cutOff = 12.5 is an angle, whatever its name says.
            auto init = inits.find(e->symbol->id);
            const Kind k = init != inits.end() ? kind(init->second, depth + 1) : Kind::unknown;
            return k != Kind::unknown ? k : named_kind(e->text);
          }
          // A member of an anonymous uniform block, a parameter: only the name tells.
          if (e->symbol->kind == SymbolKind::block_member || e->symbol->kind == SymbolKind::parameter)
            return named_kind(e->text);
          auto it = defs.find(e->symbol->id);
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
      const std::string qc = c.empty() ? "a cosine" : "'" + c + "'", qg = g.empty() ? "an angle" : "'" + g + "'";
      // theta - radians(17.5): the angle is subtracted from the cosine, not the other way.
      const std::string what = e.op != Op::sub   ? qc + " is a cosine but is compared with " + qg + ", an angle"
                               : cosine == e.args[0] ? qg + ", an angle, is subtracted from " + qc + ", a cosine"
                                                     : qc + " is a cosine but is subtracted from " + qg + ", an angle";
      out.add(unit, e.loc,
              what + ": compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), "
                     "not degrees or radians",
              c);
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_spotlight_cutoff_angle_rule() { return std::make_unique<SpotlightCutoffAngle>(); }
}  // namespace sc::lint
