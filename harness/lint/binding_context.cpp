#include "lint/binding_context.h"

#include "render/uniform_arrays.h"

namespace sc::lint {

BindingContext binding_context(const StageUnit& vertex, const StageUnit& fragment,
                               const std::vector<ReflectedUniform>& reflected, const std::string& case_file,
                               const ObjectSpec& object, bool main) {
  BindingContext ctx;
  ctx.vertex = &vertex;
  ctx.fragment = &fragment;
  for (const ReflectedUniform& u : reflected) {
    if (!u.block.empty()) ctx.block_members.push_back(u);
    else ctx.uniforms.push_back(ActiveUniform{u.name, u.type, u.array_size});
  }
  ctx.case_file = case_file;
  ctx.drawn_by = main ? "case " + case_file : "object '" + object.name + "' of case " + case_file;
  ctx.values = &object.uniforms;
  // Sizes from the expanded text the compilers saw, as run reads them.
  const DeclaredArrays arrays = declared_uniform_arrays(vertex.source.text, fragment.source.text);
  ctx.plan = plan_bindings(ctx.uniforms, object.uniforms, object.aliases, arrays);
  return ctx;
}

}  // namespace sc::lint
