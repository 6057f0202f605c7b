// A test case as plain data: what the YAML case file said, with paths resolved
// relative to the case file and every value's position kept for error messages.
// Nothing here depends on yaml-cpp, GL or OpenImageIO.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/texture.h"
#include "core/tolerance.h"

namespace sc {

using Vec3 = std::array<double, 3>;

struct SourcePos {
  int line = 0;    // 1-based in the case file; 0 = unknown
  int column = 0;  // 1-based
};

// What a sampler uniform samples: an image file or a small generated texture,
// with the sampler state the case asks for (the chapters' by default).
//   {texture: textures/regions.png, wrap: clamp_to_edge, filter: linear, mipmaps: false}
//   {generate: checker, size: 32, cells: 4, colors: [[1, 1, 1], [0, 0, 0]]}
struct TextureSource {
  enum class Generator { none, solid, checker, regions, gradient };
  std::string file;                          // resolved path (Generator::none)
  Generator generator = Generator::none;
  int width = 32, height = 32;
  int cells_x = 4, cells_y = 4;              // checker squares / regions grid, across u and v
  std::vector<std::array<double, 4>> colors; // RGBA in [0, 1]: checker 2, regions cells_x * cells_y, gradient 2, solid 1
  int axis = 0;                              // gradient: 0 along u (s), 1 along v (t)
  SamplerState sampler;
  int unit = -1;                             // texture unit; assigned by the loader when the case gives none
  SourcePos pos;                             // of the texture value
};

// One uniform value as written in YAML, before it is matched against a program.
struct UniformValue {
  enum class Scalar { boolean, integer, number };
  std::string name;             // GLSL name: "objectColor", "material.ambient", "lights[1].position"
  std::vector<double> values;   // flattened; matrices column by column
  std::vector<Scalar> kinds;    // one per value: what the YAML token looked like
  int outer = 0;                // 0 = scalar; list length otherwise (columns for a matrix)
  int inner = 0;                // 0 = flat list; inner list length (rows) for a list of lists
  SourcePos pos;                // of the value
  std::string key_path;         // "uniforms.material.ambient", "objects[0].uniforms.model"
  std::optional<TextureSource> texture;  // set for a sampler's value (values empty then)
};

struct Transform {
  Vec3 translate{0, 0, 0};
  Vec3 axis{0, 1, 0};
  double degrees = 0;
  Vec3 scale{1, 1, 1};
};

struct Camera {
  Vec3 position{0, 0, 3};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov = 45;   // vertical, degrees
  double near_plane = 0.1;
  double far_plane = 100;
};

struct ShaderPaths {
  std::string vertex;     // resolved path
  std::string fragment;
  SourcePos vertex_pos, fragment_pos;
};

// One draw of the cube. objects[0] of a case is its main object (top-level
// shaders/model/uniforms); the others come from `objects:`.
struct ObjectSpec {
  std::string name;
  ShaderPaths shaders;
  Transform model;
  std::vector<UniformValue> uniforms;
  SourcePos uniforms_pos;       // of the `uniforms:` key, else of the object (where unset samplers are reported)
  // `aliases: {lightPos: light.position}`: an active uniform named like a key that
  // the case does not bind takes the value bound to the other name (the lab's
  // handout spells some uniforms two ways); neither name is then "unused".
  std::vector<std::pair<std::string, std::string>> aliases;
  // The case file's own shaders when `run --vertex/--fragment` replaced `shaders`
  // (empty otherwise): the reference that `run --explain` compares against.
  ShaderPaths own;
};

// A further accepted golden. `renderer`, when set, limits it to renderers whose
// fingerprint ("GL_RENDERER; GL_VERSION", e.g. "softpipe; 3.3 (Core Profile) Mesa
// 22.3.6") contains that text: a renderer that needs its own golden gets one.
struct AlternateGolden {
  std::string path;
  std::string renderer;
  SourcePos pos;
};

// `expect: fail` (lit's XFAIL): the case is known not to pass, e.g. a driver bug.
// A case that then does not pass is `xfail` (not a failure); one that passes is
// `xpass` (a failure: the mark is stale). `on`, when set, limits the mark to
// renderers whose fingerprint contains it, like an alternate golden's `renderer`.
struct Expectation {
  bool fail = false;
  std::string on;
  std::string reason;
  SourcePos pos;
};

// `requires:` what a renderer must offer for the case to run at all; a case
// whose requirement is missing is `unsupported` (not run, not a failure).
// Each item is a backend ("osmesa", "egl"), a GL extension ("GL_ARB_gpu_shader_fp64")
// or a minimum GL version ("gl >= 4.0").
struct Requirement {
  std::string text;
  SourcePos pos;
};

struct CaseSpec {
  std::string file;         // the case file, as found
  std::string name;
  std::string description;  // what the case is there to catch
  int width = 256, height = 256;
  Camera camera;
  std::vector<ObjectSpec> objects;
  std::array<double, 4> clear{0, 0, 0, 1};
  std::string golden;       // resolved path; may not exist yet (bless writes it)
  SourcePos golden_pos;
  std::vector<AlternateGolden> alternates;  // the case passes if any applicable golden passes
  Tolerance tolerance;
  Expectation expect;
  std::vector<Requirement> required;  // the `requires:` key
};

}  // namespace sc
