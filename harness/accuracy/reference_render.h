// Ray-casts a case on the CPU in double precision: for each pixel centre,
// unproject through the case's camera, intersect every object's unit cube under
// its model matrix (nearest hit wins, as the depth test does) and shade the hit
// with the object's reference lighting model. No GL involved.
#pragma once
#include <string>
#include <vector>

#include "cases/case_spec.h"

namespace sc {

struct ReferenceImage {
  int width = 0, height = 0;
  std::vector<double> rgba;    // width * height * 4, unclamped, top row first
  // Which surface each pixel centre hit: -1 background, else object * 6 + face.
  // Pixels next to a change of surface are edge pixels (silhouettes, cube edges).
  std::vector<int> surface;
  bool ok = false;
  std::string error;           // why not ok: "no reference model for ..."
};

ReferenceImage render_reference(const CaseSpec& spec);

// True when some pixel within `radius` of (x, y) hit another surface.
bool near_surface_change(const ReferenceImage& ref, int x, int y, int radius);

}  // namespace sc
