#include "accuracy/case_render.h"

#include "run/draw_case.h"

namespace sc {

CaseRender CaseRenderer::render(const CaseSpec& spec) {
  CaseRender out;
  CaseResult r;
  if (!draw_case(renderer_, spec, MainSources{}, out.image, r)) {
    out.verdict = r.verdict;
    out.message = r.message;
    // A mutant that does not build is reported by its first compiler message.
    if ((r.verdict == Verdict::compile_error || r.verdict == Verdict::link_error) && !r.diagnostics.empty())
      out.message = format(r.diagnostics.front());
    return out;
  }
  out.verdict = Verdict::pass;
  out.render_ms = r.phases.draw + r.phases.readback;
  return out;
}

}  // namespace sc
