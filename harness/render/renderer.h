// The renderer interface: everything the runner needs from a GL implementation.
// OSMesa implements it today (osmesa_renderer.h); an EGL one can be added without
// touching the runner, and tests use a fake.
//
// Lifecycle: construct in the process that will draw (a forked worker, never the
// parent, because GL drivers start threads that do not survive fork), then call
// build() for each program and render() for each frame, any number of times.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/image.h"
#include "render/glsl_type.h"

namespace sc {

struct ActiveUniform {
  std::string name;    // as GL reports it: "material.ambient", "weights[0]" for arrays
  GlslType type;
  int array_size = 1;
};

struct ShaderSource {
  std::string path;    // used to map compiler messages back to the user's file
  std::string text;
};

struct ProgramBuild {
  enum class Status { ok, compile_error, link_error };
  Status status = Status::ok;
  int id = -1;                        // handle for Draw::program when ok
  Diagnostics diagnostics;            // compiler and linker messages, on the user's files
  std::vector<ActiveUniform> uniforms;
};

// One value for one uniform location (or a whole array starting at `name`).
struct UniformSetting {
  std::string name;
  GlslType type;
  int count = 1;                 // array elements
  std::vector<double> values;    // count * type.scalar_count(), matrices column-major
};

struct Draw {
  int program = -1;
  std::vector<UniformSetting> uniforms;  // every active uniform, so nothing leaks between frames
};

struct FrameSpec {
  int width = 256, height = 256;
  std::array<float, 4> clear{0, 0, 0, 1};
  std::vector<Draw> draws;               // the cube, once per draw, depth-tested
};

struct RenderOutput {
  bool ok = false;
  std::string error;                     // why, when !ok
  Image image;                           // RGBA32F, unclamped, top row first
  double draw_ms = 0, readback_ms = 0;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Compiles and links a pair. The same pair of texts again returns the cached
  // program without recompiling (and without a new JIT in llvmpipe).
  virtual ProgramBuild build(const ShaderSource& vertex, const ShaderSource& fragment) = 0;
  virtual RenderOutput render(const FrameSpec& frame) = 0;
  // GL_RENDERER and GL_VERSION: the fingerprint of what drew the image.
  virtual std::string describe() const = 0;
};

// Creates the OSMesa renderer; returns null and sets `error` if no context can be made.
std::unique_ptr<Renderer> make_osmesa_renderer(std::string& error);

}  // namespace sc
