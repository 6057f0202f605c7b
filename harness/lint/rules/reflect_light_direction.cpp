// reflect-light-direction (heuristic): reflect(I, N) wants the incident vector, from the
// light towards the fragment. The Phong code computes lightDir = normalize(lightPos -
// FragPos), which points the other way, and must call reflect(-lightDir, norm).
// Forgetting the minus moves the highlight to the wrong side of the object. The same
// holds for a directional light's lightDir = normalize(-light.direction).
#include <algorithm>
#include <cctype>

#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The name an operand reads: a variable, or a struct member ("light.position").
std::string operand_name(TIntermNode* n) {
  if (auto* s = n->getAsSymbolNode()) return symbol_name(s);
  if (auto* b = n->getAsBinaryNode()) {
    if (b->getOp() == EOpIndexDirectStruct) {
      const TTypeList* members = b->getLeft()->getType().getStruct();
      double idx;
      if (members && constant_value(b->getRight(), idx) && idx >= 0 && idx < members->size())
        return operand_name(b->getLeft()) + "." + (*members)[static_cast<size_t>(idx)].type->getFieldName().c_str();
    }
    if (b->getOp() == EOpVectorSwizzle || b->getOp() == EOpIndexDirect) return operand_name(b->getLeft());
  }
  if (auto* u = n->getAsUnaryNode()) return operand_name(u->getOperand());  // vec3(lightPos) etc.
  if (auto* a = n->getAsAggregate())
    if (a->getSequence().size() == 1) return operand_name(a->getSequence()[0]);
  return "";
}

class ReflectLightDirection : public Rule {
 public:
  const char* id() const override { return "reflect-light-direction"; }
  Severity default_severity() const override { return Severity::note; }
  const char* doc() const override { return "reflect() given the fragment-to-light direction without negating it (heuristic)"; }
  const char* help() const override {
    return "reflect(I, N) expects I to point from the light to the fragment. lightDir = normalize(lightPos - "
           "FragPos) points from the fragment to the light, so the specular term needs reflect(-lightDir, norm); "
           "without the minus the highlight appears on the wrong side.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    TIntermNode* root = unit.root();
    if (!root) return;
    auto defs = local_definitions(root);
    // normalize(L - P) or L - P, with L naming a light and P something else.
    auto frag_to_light = [&](TIntermNode* e) {
      if (auto* u = e->getAsUnaryNode())
        if (u->getOp() == EOpNormalize) e = u->getOperand();
      // A directional light: lightDir = normalize(-light.direction), the negation of a
      // uniform (not of a local such as -lightDir, which is the correct incident vector).
      if (auto* u = e->getAsUnaryNode()) {
        if (u->getOp() != EOpNegative) return false;
        TIntermSymbol* base = base_symbol(u->getOperand());
        return base && base->getQualifier().storage == EvqUniform &&
               lower(operand_name(u->getOperand())).find("light") != std::string::npos;
      }
      auto* b = e->getAsBinaryNode();
      if (!b || b->getOp() != EOpSub) return false;
      std::string l = lower(operand_name(b->getLeft())), r = lower(operand_name(b->getRight()));
      return l.find("light") != std::string::npos && r.find("light") == std::string::npos && !r.empty();
    };
    walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
      auto* a = n->getAsAggregate();
      if (!a || a->getOp() != EOpReflect || a->getSequence().size() != 2) return true;
      TIntermNode* incident = a->getSequence()[0];
      bool suspicious = frag_to_light(incident);
      std::string name;
      if (auto* s = incident->getAsSymbolNode()) {
        name = symbol_name(s);
        auto it = defs.find(s->getId());
        if (it != defs.end())
          suspicious = std::all_of(it->second.begin(), it->second.end(), [&](TIntermTyped* d) { return frag_to_light(d); });
      }
      if (!suspicious) return true;
      const TSourceLoc& loc = a->getLoc();
      std::string shown = name.empty() ? "the first argument" : "'" + name + "'";
      out.add(unit, loc.line, token_column(unit, loc.line, loc.column, "reflect"),
              "reflect() expects the light-to-fragment direction, but " + shown +
                  " points from the fragment to the light; did you mean reflect(-" + (name.empty() ? "..." : name) +
                  ", ...)?");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_reflect_light_direction_rule() { return std::make_unique<ReflectLightDirection>(); }
}  // namespace sc::lint
