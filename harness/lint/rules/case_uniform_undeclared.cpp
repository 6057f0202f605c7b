// case-uniform-undeclared: a case binds a uniform the program does not have (or has
// dropped because nothing uses it), or an array element past its size. The value goes
// nowhere, and the uniform the author meant (often a near spelling) stays zero. What binds
// is run's decision (render/binding_plan.h); this rule says why a value binds nothing.
#include "core/rule_ids.h"
#include "lint/rules/binding_util.h"
#include "lint/rules/rules.h"
#include "render/uniform_binder.h"

namespace sc::lint {
namespace {

std::string unused_message(const BindingContext& ctx, const std::string& name) {
  const DeclaredName d = find_declared(ctx, name);
  if (d.kind == DeclaredName::Kind::block_member)
    return "'" + name + "' is a member of uniform block '" + d.block +
           "', which is filled from a buffer, not from the case: binding it does nothing";
  if (d.kind == DeclaredName::Kind::uniform)
    return "'" + name + "' is declared by the shaders but not used, so binding it does nothing";
  const std::string hint = likely_uniform(name, uniform_hint_names(ctx.uniforms));
  return "'" + name + "' is not a uniform of the shader pair" + (hint.empty() ? "" : "; did you mean '" + hint + "'?");
}

class CaseUniformUndeclared : public Rule {
 public:
  const char* id() const override { return rule_id::kCaseUniformUndeclared; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "--cases: a case binds a uniform that the shader pair does not declare or use"; }
  const char* help() const override {
    return "The case sets a uniform the linked program does not have as an active uniform (or an array element "
           "past the declared size), so the value is ignored. Check the spelling against the shader, or remove "
           "the value.";
  }
  void check_bindings(const BindingContext& ctx, Findings& out) const override {
    for (size_t i = 0; i < ctx.values->size(); ++i) {
      const ValueBinding& b = ctx.plan.values[i];
      const UniformValue& v = (*ctx.values)[i];
      std::string msg;
      if (b.kind == ValueBinding::Kind::out_of_range) msg = "'" + v.name + "': " + b.why;
      else if (b.kind == ValueBinding::Kind::unused) msg = unused_message(ctx, v.name);
      else continue;
      out.add_in_file(ctx.case_file, v.pos.line, v.pos.column, msg, v.name);
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_case_uniform_undeclared_rule() { return std::make_unique<CaseUniformUndeclared>(); }
}  // namespace sc::lint
