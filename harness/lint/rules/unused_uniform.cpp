// unused-uniform: a uniform no stage of the program reads. GL drops it from the
// program (glGetUniformLocation returns -1, glUniform* silently does nothing), which
// is how a typo in a uniform's use or a forgotten term goes unnoticed. glslang does
// not warn and reflection just leaves it out.
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

// True when a stage reads a uniform named `name`: only a uniform counts, since GL matches
// uniforms with uniforms across stages, and a vertex input or a varying of that name is
// another variable (a `tint` attribute read does not read `uniform vec3 tint`).
bool reads_uniform(const GlobalUse& use, const std::string& name) {
  for (const Symbol* s : use.read)
    if (s->name == name && s->qualifiers.storage == Storage::uniform && !s->is_block()) return true;
  return false;
}

class UnusedUniform : public Rule {
 public:
  const char* id() const override { return rule_id::kUnusedUniform; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a uniform that no stage of the program uses (GL drops it; setting it does nothing)"; }
  const char* help() const override {
    return "No stage reads this uniform, so the linker removes it: glGetUniformLocation returns -1 and setting "
           "it has no effect. Either a term that should use it is missing, a use is misspelled, or the "
           "declaration can go.";
  }
  bool needs_partner() const override { return true; }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const TranslationUnit* ast = unit.ast();
    if (!ast) return;
    // Linted alone, the other stages are unknown: what this stage does not read, another may.
    std::vector<GlobalUse> uses;
    for (const StageUnit* s : unit.program) {
      if (!s->ast()) return;  // its reads are unknown (the driver says so)
      uses.push_back(global_use(*s->ast()));
    }
    if (unit.program.empty()) uses.push_back(global_use(*ast));
    const bool alone = unit.program.empty();
    for (const Symbol* s : ast->globals) {
      if (s->qualifiers.storage != Storage::uniform || s->is_block()) continue;
      const std::string& name = s->name;
      if (name.empty()) continue;
      bool read = false;
      for (const GlobalUse& u : uses) read = read || reads_uniform(u, name);
      if (read) continue;
      if (alone) {
        out.add(unit, s->loc,
                "uniform '" + name + "' is not used in this stage (lint it with the program's other stages to "
                "know whether GL drops it)",
                name);
        out.demote_last_to_note();
      } else {
        out.add(unit, s->loc,
                "uniform '" + name + "' is declared but never used by any stage of the program: GL drops it and "
                "setting it does nothing",
                name);
      }
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_unused_uniform_rule() { return std::make_unique<UnusedUniform>(); }
}  // namespace sc::lint
