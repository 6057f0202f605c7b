// --mesa: a second compiler. Mesa catches what glslang 12 misses (interpolation
// mismatches, inputs never written, uninitialised use) and reports columns.
// The GL context (OSMesa or EGL, render/gl_context.h) is loaded with dlopen only
// when --mesa is given, so `shadercheck` never links GL; one core 3.3 context
// serves every pair of a run.
#pragma once
#include <memory>
#include <string>

#include "core/diagnostic.h"
#include "lint/rule.h"

namespace sc::lint {

class MesaChecker {
 public:
  // Loads a GL library and makes a context current; null (and `error`) when it cannot.
  static std::unique_ptr<MesaChecker> open(std::string& error);
  virtual ~MesaChecker() = default;
  // Compiles each stage (and links them when `fragment` is given). Diagnostics use the
  // rule ids "mesa-compile" and "mesa-link" and point at the user's files.
  virtual Diagnostics check(const StageUnit* vertex, const StageUnit* fragment) = 0;
};

// Merges Mesa's findings into glslang's: a Mesa error on a line where glslang already
// reported an error lends it its column and is dropped; the rest are kept.
void merge_mesa(Diagnostics& glslang_findings, Diagnostics&& mesa_findings);

}  // namespace sc::lint
