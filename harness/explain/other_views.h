// Other looks at a case, for telling a real fix from one that only suits the case's
// view (docs/GRADING.md, "Which term is wrong", step 1). An edit can make one image pass
// by undoing the mistake, or by a second mistake that hides the first from that camera
// and light alone: in materials-emerald-away the view vector made the light's removes
// the highlight that an unnormalised light vector put there. Seen from elsewhere, with
// the lights moved too, the real fix still draws what the reference draws; the
// compensating edit draws something else.
#pragma once
#include "cases/case_spec.h"

namespace sc {

// The case with its camera turned about the target (about its up axis) and every light
// position (a vec3 uniform whose name ends in "pos" or "position", the camera's viewPos
// aside) turned the other way about the vertical axis: views in which no coincidence of
// the case's own arrangement holds. Two, so that one of them shows what the other hides
// (a highlight, a face turned away).
struct OtherView {
  double camera_degrees, light_degrees;
};
inline constexpr OtherView kOtherViews[] = {{55.0, -40.0}, {-80.0, 65.0}};
CaseSpec other_view(const CaseSpec& spec, const OtherView& v);

// The case's camera with every light placed where it puts a highlight in the middle of
// the face of the main object that is turned most towards the camera: the light's
// direction there is the view's mirrored about the face's normal. A narrow highlight
// (emerald's shininess, 76.8) is seen nowhere else, and without it any edit that takes
// the specular term away passes.
CaseSpec highlight_view(const CaseSpec& spec);

}  // namespace sc
