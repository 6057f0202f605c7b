// case-uniform-unbound: the shaders use a uniform that the case never sets (and that
// shadercheck does not set itself), so it renders with zero: a black light colour or
// a zero shininess that pow() turns into a flat highlight. An array counts element by
// element, as arrays of structs do: the elements no value reaches render as zero too.
// A sampler given no texture is reported as well: run refuses to draw it.
// What binds is run's decision (render/binding_plan.h).
#include "core/rule_ids.h"
#include "lint/rules/binding_util.h"
#include "lint/rules/rules.h"
#include "render/uniform_binder.h"

namespace sc::lint {
namespace {

// "0", "0 and 2", "0, 2 and 3".
std::string element_list(const std::vector<int>& elements) {
  std::string out;
  for (size_t i = 0; i < elements.size(); ++i)
    out += (i == 0 ? "" : i + 1 == elements.size() ? " and " : ", ") + std::to_string(elements[i]);
  return out;
}

// The case file comes last, so the rest of the message reads the same wherever it is.
std::string unbound_message(const BindingContext& ctx, const ActiveUniform& a, const UniformBinding& b) {
  const std::string by = " by " + ctx.drawn_by;
  if (!b.unset_elements.empty()) {
    const bool one = b.unset_elements.size() == 1;
    return "uniform '" + b.name + "' is used but its element" + (one ? " " : "s ") + element_list(b.unset_elements) +
           (one ? " is never bound (it renders as zero)" : " are never bound (they render as zero)") + by;
  }
  const std::string builtin = builtin_uniform_type(a.name);
  if (builtin.empty()) return "uniform '" + b.name + "' is used but never bound (it renders as zero)" + by;
  return "uniform '" + b.name + "' is used but never bound (it renders as zero: shadercheck sets '" + a.name +
         "' only when it is a " + builtin + ", not a " + glsl::type_name(a.type) + (a.array_size > 1 ? " array" : "") +
         ")" + by;
}

// A sampler the draw gives no texture: run stops with an error (it would read unit 0).
std::string no_texture_message(const BindingContext& ctx, const ActiveUniform& a, const UniformBinding& b) {
  const std::string why = is_texture_sampler(a.type) && a.array_size == 1
                              ? "run stops with an error: it would read whatever unit 0 holds; add `" + b.name +
                                    ": {texture: PATH}` or `{generate: ...}`"
                              : "a case gives textures only to single sampler2D uniforms, so run stops with an error";
  return "sampler '" + b.name + "' (" + glsl::type_name(a.type) + (a.array_size > 1 ? " array" : "") +
         ") is used but never given a texture (" + why + ") by " + ctx.drawn_by;
}

class CaseUniformUnbound : public Rule {
 public:
  const char* id() const override { return rule_id::kCaseUniformUnbound; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "--cases: a uniform the shaders use but the case never binds (it stays zero)"; }
  const char* help() const override {
    return "The program uses this uniform (or these elements of an array) and neither the case nor shadercheck "
           "(model, view and projection as mat4, viewPos as vec3) sets it, so it is zero when the case renders. "
           "Add it to the uniforms of the case or of the object named. A sampler the case gives no texture "
           "stops run with an error.";
  }
  void check_bindings(const BindingContext& ctx, Findings& out) const override {
    for (size_t u = 0; u < ctx.uniforms.size(); ++u) {
      const UniformBinding& b = ctx.plan.uniforms[u];
      const bool partly = b.kind == UniformBinding::Kind::set && !b.unset_elements.empty();
      const bool no_texture = b.kind == UniformBinding::Kind::no_texture;
      if (b.kind != UniformBinding::Kind::unbound && !partly && !no_texture) continue;
      const ActiveUniform& a = ctx.uniforms[u];
      const std::string msg = no_texture ? no_texture_message(ctx, a, b) : unbound_message(ctx, a, b);
      // One finding per draw that leaves it out: two cases missing it are two findings.
      const std::string symbol = ctx.drawn_by + ": " + b.name;
      const StageUnit* where = nullptr;
      if (const Symbol* decl = uniform_declaration(ctx, a.name, where)) out.add(*where, decl->loc, msg, symbol);
      else out.add_in_file(ctx.case_file, 0, 0, msg, symbol);
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_case_uniform_unbound_rule() { return std::make_unique<CaseUniformUnbound>(); }
}  // namespace sc::lint
