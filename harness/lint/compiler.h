// glslang as a library: process initialisation (once), compiling one stage,
// linking a pair, reflection, and turning glslang's text info log into
// Diagnostics on the user's own files and lines.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "lint/rule.h"

namespace sc::lint {

// Calls glslang::InitializeProcess() the first time (thread-safe); later calls do nothing.
void ensure_glslang_initialized();

// Parses unit.source.text with glslang (GLSL 330 core when there is no #version; all
// errors, not the first); sets unit.shader, unit.parsed and unit.compiler.
void compile_stage(StageUnit& unit);

struct LinkResult {
  std::unique_ptr<glslang::TProgram> program;
  bool linked = false;
  Diagnostics diagnostics;                 // link errors, placed at the declaration they name
  std::vector<ReflectedUniform> uniforms;  // active uniforms, when linked
};

// Links two parsed stages and reflects the program's active uniforms.
LinkResult link_stages(StageUnit& vertex, StageUnit& fragment);

// The GLSL type name of a GL type enum as reflection reports it ("vec3"; "" if unknown).
std::string gl_type_name(int gl_enum);

// Parses a glslang info log ("ERROR: name:line: 'tok' : msg"). Exposed for tests.
Diagnostics parse_glslang_log(const std::string& log, const StageUnit& unit, const std::string& rule);

}  // namespace sc::lint
