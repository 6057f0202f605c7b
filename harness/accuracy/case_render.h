// Renders a case to an image in a worker: build each object's program, bind its
// uniforms, draw. The same steps as CaseRunner::run up to the comparison, which
// the accuracy commands do themselves (against a golden, a reference render and
// several comparators at once). Shader texts are cached per path for the
// worker's lifetime: mutants live in files of their own.
#pragma once
#include <map>
#include <string>

#include "cases/case_spec.h"
#include "core/image.h"
#include "render/renderer.h"
#include "report/case_result.h"

namespace sc {

struct CaseRender {
  Verdict verdict = Verdict::error;  // pass = rendered; compile_error, link_error, error otherwise
  std::string message;
  Image image;                       // RGBA32F as drawn
  double render_ms = 0;              // draw + readback
};

class CaseRenderer {
 public:
  explicit CaseRenderer(Renderer& renderer) : renderer_(renderer) {}
  CaseRender render(const CaseSpec& spec);

 private:
  Renderer& renderer_;
  std::map<std::string, std::string> sources_;
};

}  // namespace sc
