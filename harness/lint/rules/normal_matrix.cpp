// normal-matrix: normals transform with the inverse transpose of the model matrix.
// mat3(model) * aNormal is right only while model has no non-uniform scale; with one,
// normals tilt and the diffuse and specular terms go wrong. A note: the case may be
// intentional (uniform scale only) and the fix costs a matrix inverse per vertex.
#include <algorithm>
#include <cctype>

#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

bool names_normal(TIntermNode* n) {
  return any_node(n, [](TIntermNode* c) {
    auto* s = c->getAsSymbolNode();
    if (!s) return false;
    std::string name = symbol_name(s);
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
    return name.find("normal") != std::string::npos;
  });
}

bool inverts(TIntermNode* n) {
  return any_node(n, [](TIntermNode* c) {
    auto* u = c->getAsUnaryNode();
    return u && (u->getOp() == EOpMatrixInverse || u->getOp() == EOpTranspose);
  });
}

class NormalMatrix : public Rule {
 public:
  const char* id() const override { return "normal-matrix"; }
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
    TIntermNode* root = unit.root();
    if (!root) return;
    walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>& parents) {
      // vec3(model * vec4(aNormal, 0.0)): the same mistake written with a vec4.
      if (auto* b = n->getAsBinaryNode()) {
        auto* ctor = b->getRight()->getAsAggregate();
        double w = 1;
        if (b->getOp() == EOpMatrixTimesVector && b->getLeft()->getType().isMatrix() &&
            b->getLeft()->getType().getMatrixCols() == 4 && !inverts(b->getLeft()) && ctor &&
            ctor->getOp() == EOpConstructVec4 && ctor->getSequence().size() == 2 &&
            names_normal(ctor->getSequence()[0]) && constant_value(ctor->getSequence()[1], w) && w == 0) {
          const TSourceLoc& loc = b->getLoc();
          out.add(unit, loc.line, loc.column,
                  "normal transformed by the model matrix: wrong under non-uniform scale; use "
                  "mat3(transpose(inverse(model))) or a normal-matrix uniform");
        }
        return true;
      }
      auto* a = n->getAsAggregate();
      if (!a || a->getOp() != EOpConstructMat3x3 || a->getSequence().size() != 1 || parents.empty()) return true;
      auto* arg = a->getSequence()[0]->getAsTyped();
      if (!arg || !arg->getType().isMatrix() || arg->getType().getMatrixCols() != 4 || inverts(arg)) return true;
      auto* use = parents.back()->getAsBinaryNode();
      if (!use || use->getOp() != EOpMatrixTimesVector || use->getLeft() != a || !names_normal(use->getRight()))
        return true;
      const TSourceLoc& loc = a->getLoc();
      out.add(unit, loc.line, token_column(unit, loc.line, loc.column, "mat3"),
              "normal transformed by mat3(model): wrong under non-uniform scale; use "
              "mat3(transpose(inverse(model))) or a normal-matrix uniform");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_normal_matrix_rule() { return std::make_unique<NormalMatrix>(); }
}  // namespace sc::lint
