#include "explain/explain_hook.h"

#include "explain/explain.h"

namespace sc {

std::function<void(Renderer&, const CaseSpec&, const Image&, CaseResult&)> explain_hook() {
  return [](Renderer& renderer, const CaseSpec& spec, const Image& render, CaseResult& r) {
    if (spec.objects.empty()) return;
    const ObjectSpec& main = spec.objects[0];
    CaseSpec reference = spec;
    ExplainInput in;
    if (!main.own.vertex.empty()) {
      // run --vertex/--fragment: the replaced stages are the ones to explain.
      reference.objects[0].shaders.vertex = main.own.vertex;
      reference.objects[0].shaders.fragment = main.own.fragment;
      in.vertex = main.own.vertex != main.shaders.vertex;
      in.fragment = main.own.fragment != main.shaders.fragment;
    } else {
      in.vertex = in.fragment = true;  // the case's own shaders fail: any stage may be at fault
    }
    in.reference = &reference;
    in.theirs = &render;
    Explanation e = explain_difference(renderer, in);
    if (!e.ran) return;
    r.diagnostics.push_back(explanation_note(e, in.fragment || !in.vertex ? main.shaders.fragment : main.shaders.vertex));
  };
}

}  // namespace sc
