// case-value-type: a case's YAML value does not fit the GLSL type of the uniform it
// binds (three numbers for a vec4, a scalar for a mat4, a number for a sampler). The
// renderer would reject the case at run time; the linter says so before anything is drawn,
// from run's own plan of the values (render/binding_plan.h) and in run's words.
#include "core/rule_ids.h"
#include "lint/rules/binding_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

class CaseValueType : public Rule {
 public:
  const char* id() const override { return rule_id::kCaseValueType; }
  Severity default_severity() const override { return Severity::error; }
  const char* doc() const override { return "--cases: a case's YAML value does not fit the GLSL type of its uniform"; }
  const char* help() const override {
    return "The value's shape (a number, a list of N numbers, a list of columns) must match the uniform's GLSL "
           "type: 3 numbers for a vec3, 4 columns of 4 for a mat4, true/false for a bool, a texture "
           "({texture: PATH} or {generate: ...}) for a sampler2D.";
  }
  void check_bindings(const BindingContext& ctx, Findings& out) const override {
    for (size_t i = 0; i < ctx.values->size(); ++i) {
      const ValueBinding& b = ctx.plan.values[i];
      if (b.kind != ValueBinding::Kind::misfit) continue;
      const UniformValue& v = (*ctx.values)[i];
      out.add_in_file(ctx.case_file, v.pos.line, v.pos.column, "'" + v.name + "': " + b.why, v.name);
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_case_value_type_rule() { return std::make_unique<CaseValueType>(); }
}  // namespace sc::lint
