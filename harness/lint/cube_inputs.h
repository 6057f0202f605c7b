// The lab's cube against a vertex shader's inputs: the one decision of vertex-input-location.
// The lint rule reports it (lint --cases), and run/ and grade (draw_case) for each case they
// draw, with the same words. The cube's inputs are data: render/cube_mesh.h, kCubeAttributes.
#pragma once
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "lint/frontend/ast.h"
#include "render/cube_mesh.h"

namespace sc::lint {

struct CubeInputProblem {
  const Symbol* input;
  std::string message;
};

// The inputs of a vertex shader (its whole tree) that main() reads from a location where the
// cube feeds nothing, or feeds another attribute than the input's name says (aNormal at 0).
// Inputs the shader never reads, and inputs without layout(location), are not judged.
std::vector<CubeInputProblem> cube_input_problems(const TranslationUnit& vertex);

// The parts of an identifier, lowercased: camelCase, snake_case, digits and acronyms split
// (aNormalMapTexCoords -> a normal map tex coords, in_texcoord0 -> in texcoord 0, inUV -> in uv).
std::vector<std::string> name_parts(const std::string& name);

// The cube attribute a vertex input's name says it holds, by whole parts, not substrings
// (aExposure holds no position, vertexColor no texture coordinates), and by the last part
// that says anything: aNormalMapTexCoords are texture coordinates, aTexIndex is none. One
// decision for vertex-input-location and texture-coordinates. Null when the name says none.
const CubeAttribute* named_cube_attribute(const std::string& name);

// The same, from a vertex shader's (#include-expanded) text, as `vertex-input-location`
// warnings on `path` at the lines of `text`; none when the front end cannot read it whole.
Diagnostics check_cube_inputs(const std::string& path, const std::string& text);

}  // namespace sc::lint
