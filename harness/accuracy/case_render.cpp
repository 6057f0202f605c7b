#include "accuracy/case_render.h"

#include "core/text_util.h"
#include "render/scene.h"
#include "render/uniform_binder.h"

namespace sc {

CaseRender CaseRenderer::render(const CaseSpec& spec) {
  CaseRender out;
  FrameSpec frame;
  frame.width = spec.width;
  frame.height = spec.height;
  for (int i = 0; i < 4; ++i) frame.clear[i] = static_cast<float>(spec.clear[i]);
  const Mat4 view = view_matrix(spec.camera), projection = projection_matrix(spec.camera, spec.width, spec.height);
  for (const ObjectSpec& obj : spec.objects) {
    ShaderSource vs{obj.shaders.vertex, ""}, fs{obj.shaders.fragment, ""};
    for (ShaderSource* s : {&vs, &fs}) {
      auto it = sources_.find(s->path);
      if (it == sources_.end()) {
        std::string why;
        if (!read_text_file(s->path, s->text, &why)) {
          out.message = "cannot read shader " + s->path + ": " + why;
          return out;
        }
        sources_[s->path] = s->text;
      } else {
        s->text = it->second;
      }
    }
    ProgramBuild build = renderer_.build(vs, fs);
    if (build.status != ProgramBuild::Status::ok) {
      out.verdict = build.status == ProgramBuild::Status::compile_error ? Verdict::compile_error : Verdict::link_error;
      out.message = build.diagnostics.empty() ? "build failed" : format(build.diagnostics.front());
      return out;
    }
    BuiltinUniforms builtins;
    builtins.model = model_matrix(obj.model);
    builtins.view = view;
    builtins.projection = projection;
    builtins.view_pos = spec.camera.position;
    Binding binding = bind_uniforms(build.uniforms, obj.uniforms, builtins, spec.file, obj.name);
    if (has_errors(binding.diagnostics)) {
      out.message = "the case's uniform values do not fit the program";
      return out;
    }
    frame.draws.push_back(Draw{build.id, std::move(binding.settings)});
  }
  RenderOutput r = renderer_.render(frame);
  if (!r.ok) {
    out.message = "rendering failed: " + r.error;
    return out;
  }
  out.verdict = Verdict::pass;
  out.render_ms = r.draw_ms + r.readback_ms;
  out.image = std::move(r.image);
  return out;
}

}  // namespace sc
