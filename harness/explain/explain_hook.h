// `run --explain`: the CaseRunner hook that names the likely cause of a failing
// image (explain.h), comparing the render with the case's own shaders.
#pragma once
#include <functional>

#include "cases/case_spec.h"
#include "core/image.h"
#include "render/renderer.h"
#include "run/case_result.h"

namespace sc {

std::function<void(Renderer&, const CaseSpec&, const Image&, CaseResult&)> explain_hook();

}  // namespace sc
