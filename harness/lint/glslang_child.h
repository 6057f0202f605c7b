// glslang, run where it cannot take the linter down: glslang 12 itself crashes on some
// inputs (glslangValidator segfaults on glslang's own Test/glsl.nullInitializer.error.vert
// and spv.atomicRvalue.error.vert), and a crash in-process would lose the report of every
// other file of the run. Each program's compile and link run in a forked child (forked
// after glslang is initialised, so it costs no start-up), which writes back what glslang
// said; a child that dies, or runs past the time limit, is reported on the stage it was
// compiling, and the linter's own rules still run.
#pragma once
#include <string>
#include <vector>

#include "lint/rule.h"

namespace sc::lint {

struct GlslangStageOutcome {
  bool reached = false;       // the child got to this stage (false: it died before)
  bool compiled = false;
  bool vulkan_only = false;   // rejected as OpenGL GLSL, accepted as Vulkan GLSL
  std::string log;            // glslang's info log
};

struct GlslangUniform {
  std::string name;
  int gl_type = 0;  // the GL type enum reflection reports
  int size = 1;
  std::string block;  // the uniform block it is a member of ("Lights"); "" for the default block
};

struct GlslangOutcome {
  std::vector<GlslangStageOutcome> stages;  // one per stage given, in order
  bool linked = false;
  std::string link_log;
  std::vector<GlslangUniform> uniforms;     // active uniforms, when linked
  std::string failure;                      // how the child ended, when not normally ("signal 11", "ran past 20 s")
};

// Compiles each stage as its language says (a stage rejected as OpenGL GLSL is tried as Vulkan
// GLSL too), and links them when `link` and every stage compiled.
GlslangOutcome run_glslang(const std::vector<const StageUnit*>& stages, bool link);

}  // namespace sc::lint
