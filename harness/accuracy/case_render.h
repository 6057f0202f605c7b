// Renders a case to an image in a worker (draw_case, as CaseRunner does); the
// accuracy commands then compare it themselves (against a golden, a reference
// render and several comparators at once). Mutants live in files of their own.
#pragma once
#include <string>

#include "cases/case_spec.h"
#include "core/image.h"
#include "render/renderer.h"
#include "run/case_result.h"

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
};

}  // namespace sc
