// The uniform arrays a shader pair declares, with their sizes as written:
//   #define NR_POINT_LIGHTS 4
//   uniform PointLight pointLights[NR_POINT_LIGHTS];   -> pointLights: 4 ("NR_POINT_LIGHTS")
// GL reports only the active elements of an array, so this is what tells a case's
// `pointLights[4].position` (out of range: an error) from an element the program
// does not read (a warning). Sizes given by an integer literal, a #define of one, or
// a `const int` are understood; anything else is left to GL's count.
#pragma once
#include <string>

#include "render/uniform_binder.h"

namespace sc {

DeclaredArrays declared_uniform_arrays(const std::string& vertex_text, const std::string& fragment_text);

}  // namespace sc
