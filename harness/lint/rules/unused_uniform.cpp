// unused-uniform: a uniform no stage of the program reads. GL drops it from the
// program (glGetUniformLocation returns -1, glUniform* silently does nothing), which
// is how a typo in a uniform's use or a forgotten term goes unnoticed. glslang does
// not warn and reflection just leaves it out, so the declaration line comes from the
// token scan.
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

class UnusedUniform : public Rule {
 public:
  const char* id() const override { return "unused-uniform"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a uniform that no stage of the program uses (GL drops it; setting it does nothing)"; }
  const char* help() const override {
    return "No stage reads this uniform, so the linker removes it: glGetUniformLocation returns -1 and setting "
           "it has no effect. Either a term that should use it is missing, a use is misspelled, or the "
           "declaration can go.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    TIntermNode* root = unit.root();
    if (!root) return;
    GlobalUse use = global_use(root);
    GlobalUse other;
    if (unit.partner && unit.partner->root()) other = global_use(unit.partner->root());
    for (TIntermSymbol* s : linker_objects(root)) {
      if (s->getQualifier().storage != EvqUniform || s->getType().getBasicType() == EbtBlock) continue;
      std::string name = symbol_name(s);
      if (name.empty() || name.compare(0, 3, "gl_") == 0) continue;
      if (use.read.count(name) || other.read.count(name)) continue;
      const Declaration* d = find_declaration(unit.scan, name, {"uniform"});
      out.add(unit, d ? d->line : 0, d ? d->column : 0,
              "uniform '" + name + "' is declared but never used" +
                  (unit.partner ? " by either stage" : "") + ": GL drops it and setting it does nothing");
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_unused_uniform_rule() { return std::make_unique<UnusedUniform>(); }
}  // namespace sc::lint
