// glslang as a library, through its public API only (glslang/Public/ShaderLang.h and
// ResourceLimits.h, the same on glslang 12, 15 and 16): process initialisation
// (once), compiling one stage, linking a pair, reflection of the active uniforms,
// and turning glslang's text info log into Diagnostics on the user's own files and
// lines. (The lint rules read lint/frontend's syntax tree, not glslang's.)
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "lint/rule.h"

namespace glslang {
class TProgram;
}

namespace sc::lint {

// Calls glslang::InitializeProcess() the first time (thread-safe); later calls do nothing.
void ensure_glslang_initialized();

// Compiles unit.source.text with glslang (GLSL 330 core when there is no #version; all
// errors, not the first); sets unit.shader, unit.compiled and unit.compiler.
void compile_stage(StageUnit& unit);

struct LinkResult {
  std::shared_ptr<glslang::TProgram> program;  // refers to the stages' shaders: release it first
  bool linked = false;
  Diagnostics diagnostics;                 // link errors, placed at the declaration they name
  std::vector<ReflectedUniform> uniforms;  // active uniforms, when linked
};

// Links two compiled stages and reflects the program's active uniforms. Link errors
// are placed at the declaration they name (from the front end's syntax tree).
LinkResult link_stages(StageUnit& vertex, StageUnit& fragment);

// The GLSL type name of a GL type enum as reflection reports it ("vec3"; "" if unknown).
std::string gl_type_name(int gl_enum);

// Parses a glslang info log: "ERROR: name:line: 'tok' : msg" (glslang 12; the column is
// that of the quoted token on the line) or "ERROR: name:line:col: ..." (15 and later).
// Exposed for tests.
Diagnostics parse_glslang_log(const std::string& log, const StageUnit& unit, const std::string& rule);

}  // namespace sc::lint
