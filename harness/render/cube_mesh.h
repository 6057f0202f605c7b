// The lab's cube: 36 vertices (12 triangles), positions +-0.5, one normal per
// face; interleaved position (location 0, aPos) and normal (location 1, aNormal).
#pragma once
#include <array>

namespace sc {

constexpr int kCubeVertexCount = 36;
constexpr int kCubeFloatsPerVertex = 6;
const std::array<float, kCubeVertexCount * kCubeFloatsPerVertex>& cube_vertices();

}  // namespace sc
