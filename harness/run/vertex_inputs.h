// The cube feeds two vertex inputs: positions at location 0 (aPos) and normals at
// location 1 (aNormal). A vertex shader whose inputs sit elsewhere reads the
// default (0, 0, 0, 1) and fails every case with no message from GL: this says
// why, on the shader's own line.
#pragma once
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "render/renderer.h"

namespace sc {

// Warnings (rule `vertex-input-location`) for the program's active inputs that
// the cube does not feed, or feeds with the other attribute ("aNormal is at
// location 2; the cube feeds aPos at 0 and aNormal at 1"), located at the
// input's declaration in `vertex` when it can be found.
Diagnostics check_vertex_inputs(const std::vector<ActiveAttribute>& inputs, const ShaderSource& vertex);

// Where `name` is declared in GLSL `text` with `qualifier` ("in", "uniform") on the
// same line: 1-based line and column of the name, or {0, 0}. Comments are skipped.
std::pair<int, int> find_declaration(const std::string& text, const std::string& name, const std::string& qualifier);

}  // namespace sc
