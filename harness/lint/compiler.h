// glslang as a library, through its public API only (glslang/Public/ShaderLang.h and
// ResourceLimits.h, the same on glslang 12, 15 and 16): process initialisation
// (once), compiling a program's stages and linking them (in a child process:
// lint/glslang_child.h), reflection of the active uniforms, and turning glslang's text
// info log into Diagnostics on the user's own files and lines. (The lint rules read
// lint/frontend's syntax tree, not glslang's.)
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "lint/rule.h"

namespace sc::lint {

// Calls glslang::InitializeProcess() the first time (thread-safe); later calls do nothing.
void ensure_glslang_initialized();

struct LinkResult {
  bool linked = false;
  Diagnostics diagnostics;                 // link errors, placed at the declaration they name
  std::vector<ReflectedUniform> uniforms;  // active uniforms, when linked
};

// Compiles each stage with glslang (all errors, not the first), as its language says: OpenGL
// GLSL (a file without #version as language.default_version) or Vulkan GLSL; then, when `link`
// and every stage compiled, links them (pipeline order) and reflects the program's active
// uniforms. Sets each unit's compiled and compiler (a stage glslang rejects as OpenGL GLSL but
// accepts as Vulkan GLSL gets one `target` warning instead of its errors: unit.vulkan_only).
// glslang runs in a child process (lint/glslang_child.h): if it crashes or hangs, the stage
// says so and nothing else is lost. Link errors are placed at the declaration they name.
LinkResult compile_and_link(const std::vector<StageUnit*>& stages, bool link);

// Parses a glslang info log: "ERROR: name:line: 'tok' : msg" (glslang 12; the column is
// that of the quoted token on the line) or "ERROR: name:line:col: ..." (15 and later).
// Exposed for tests.
Diagnostics parse_glslang_log(const std::string& log, const StageUnit& unit, const std::string& rule);

// Removes from `out` the errors a UTF-8 byte-order mark at the start of the unit's file
// causes (those on line 1, and "#version must occur first" / "must appear on the first
// line" when only comments precede the directive); true when it removed any. The glslang
// pass reports the mark itself, once; Mesa's --mesa pass drops its own copies with this.
bool drop_bom_errors(const StageUnit& unit, Diagnostics& out);

}  // namespace sc::lint
