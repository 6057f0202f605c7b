#include "run/draw_case.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/elapsed.h"
#include "core/rule_ids.h"
#include "core/text_util.h"
#include "image/compare.h"
#include "lint/cube_inputs.h"
#include "lint/source.h"
#include "render/scene.h"
#include "render/uniform_binder.h"
#include "run/textures.h"
#include "render/uniform_arrays.h"

namespace fs = std::filesystem;

namespace sc {
bool draw_case(Renderer& renderer, const CaseSpec& spec, const MainSources& main, Image& out, CaseResult& r) {
  const Mat4 view = view_matrix(spec.camera);
  const Mat4 projection = projection_matrix(spec.camera, spec.width, spec.height);
  FrameSpec frame;
  frame.width = spec.width;
  frame.height = spec.height;
  for (int i = 0; i < 4; ++i) frame.clear[i] = static_cast<float>(spec.clear[i]);

  bool binding_error = false;
  for (size_t k = 0; k < spec.objects.size(); ++k) {
    const ObjectSpec& obj = spec.objects[k];
    auto t0 = Clock::now();
    ShaderSource vs{obj.shaders.vertex, ""}, fs_src{obj.shaders.fragment, ""};
    if (k == 0 && main.vertex) vs = *main.vertex;
    if (k == 0 && main.fragment) fs_src = *main.fragment;
    for (ShaderSource* s : {&vs, &fs_src}) {
      if (k == 0 && ((s == &vs && main.vertex) || (s == &fs_src && main.fragment))) continue;
      std::string why;
      if (!read_source_file(main.unsaved, s->path, s->text, &why)) {
        r.verdict = Verdict::error;
        r.message = "cannot read shader " + s->path + ": " + why;
        return false;
      }
    }
    // `#include` is expanded the way lint expands it (lint/source.h: one resolver,
    // the same folder rule), so a shader that lints clean with an include also draws.
    lint::SourceText expanded[2];
    bool has_include[2] = {false, false};
    {
      int i = 0;
      for (ShaderSource* s : {&vs, &fs_src}) {
        if (s->text.find("include") != std::string::npos) {
          lint::load_source_text(s->path, s->text, {}, expanded[i], main.unsaved);
          has_include[i] = expanded[i].files.size() > 1 || !expanded[i].diagnostics.empty();
          if (!expanded[i].diagnostics.empty()) {
            r.diagnostics.insert(r.diagnostics.end(), expanded[i].diagnostics.begin(), expanded[i].diagnostics.end());
            r.verdict = Verdict::compile_error;
            r.message = "the shaders of '" + obj.name + "' do not compile (an #include cannot be expanded)";
            return false;
          }
          if (has_include[i]) s->text = expanded[i].text;
        }
        ++i;
      }
    }
    r.phases.load += ms_since(t0);
    auto t1 = Clock::now();
    ProgramBuild build = renderer.build(vs, fs_src);
    r.phases.build += ms_since(t1);
    // The compiler saw the expanded text: put its lines back on the files they came from.
    for (int i = 0; i < 2; ++i) {
      if (!has_include[i]) continue;
      const std::string& path = i == 0 ? vs.path : fs_src.path;
      for (Diagnostic& d : build.diagnostics) {
        if (d.file != path || d.line <= 0) continue;
        const lint::Origin o = expanded[i].origin(d.line);
        d.file = expanded[i].files[static_cast<size_t>(o.file)];
        d.line = o.line;
      }
    }
    r.diagnostics.insert(r.diagnostics.end(), build.diagnostics.begin(), build.diagnostics.end());
    if (build.status != ProgramBuild::Status::ok) {
      bool compile = build.status == ProgramBuild::Status::compile_error;
      r.verdict = compile ? Verdict::compile_error : Verdict::link_error;
      int errors = 0;
      for (const auto& d : build.diagnostics) errors += d.severity == Severity::error;
      r.message = std::string(compile ? "the shaders of '" : "the program of '") + obj.name +
                  (compile ? "' do not compile" : "' does not link") + " (" + std::to_string(errors) + " error" +
                  (errors == 1 ? "" : "s") + ")";
      return false;
    }
    BuiltinUniforms builtins;
    builtins.model = model_matrix(obj.model);
    builtins.view = view;
    builtins.projection = projection;
    builtins.view_pos = spec.camera.position;
    std::string label = "'" + obj.name + "' (" + fs::path(vs.path).filename().string() + " + " +
                        fs::path(fs_src.path).filename().string() + ")";
    // Inputs at locations the cube does not feed read (0, 0, 0, 1): say so, on the shader's line,
    // in the words of lint's vertex-input-location (one decision: lint/cube_inputs.h).
    Diagnostics inputs = lint::check_cube_inputs(vs.path, vs.text);
    if (has_include[0])
      for (Diagnostic& d : inputs) {
        const lint::Origin o = expanded[0].origin(d.line);
        d.file = expanded[0].files[static_cast<size_t>(o.file)];
        d.line = o.line;
      }
    r.diagnostics.insert(r.diagnostics.end(), inputs.begin(), inputs.end());
    BindContext context;
    context.arrays = declared_uniform_arrays(vs.text, fs_src.text);
    context.uniforms_pos = obj.uniforms_pos;
    Binding binding = bind_uniforms(build.uniforms, obj.uniforms, builtins, spec.file, label, obj.aliases, context);
    r.diagnostics.insert(r.diagnostics.end(), binding.diagnostics.begin(), binding.diagnostics.end());
    if (has_errors(binding.diagnostics)) binding_error = true;
    Draw draw{build.id, std::move(binding.settings), {}};
    // Textures: decoded once per worker by content (run/textures.h), handed over as pixels.
    auto t2 = Clock::now();
    long long texels = 0;
    for (const SamplerBinding& sb : binding.samplers) {
      const UniformValue& v = obj.uniforms[sb.value];
      TextureRef tex;
      std::string why;
      if (!load_texture(*v.texture, texels, tex, why)) {
        r.diagnostics.push_back(make_error(spec.file, v.texture->pos.line, v.texture->pos.column,
                                           rule_id::kCaseValue, v.key_path + ": " + why));
        r.verdict = Verdict::error;
        r.message = "a texture of the case cannot be used: " + why;
        return false;
      }
      draw.textures.push_back(TextureBinding{sb.unit, std::move(tex), v.texture->sampler});
    }
    r.phases.load += ms_since(t2);
    frame.draws.push_back(std::move(draw));
  }
  if (binding_error) {
    r.verdict = Verdict::error;
    r.message = "the case's uniform values do not fit the program";
    return false;
  }
  RenderOutput ro = renderer.render(frame);
  r.phases.draw += ro.draw_ms;
  r.phases.readback += ro.readback_ms;
  if (!ro.ok) {
    r.verdict = Verdict::error;
    r.message = "rendering failed: " + ro.error;
    return false;
  }
  out = std::move(ro.image);
  return true;
}

}  // namespace sc
