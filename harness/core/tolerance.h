// How close a render must be to its golden. Plain data shared by the case loader
// (which reads it from YAML) and the comparator (which applies it).
#pragma once
#include <string>
#include <vector>

namespace sc {

struct Tolerance {
  std::string profile = "default";
  // A channel differs when |render - golden| > threshold (values in [0,1] for PNG
  // goldens after 8-bit quantisation; for EXR also a relative part for HDR values).
  double threshold = 2.5 / 255.0;
  double relative = 0.0;
  // A differing pixel is forgiven when a pixel within `radius` in the other image
  // matches it, checked both ways (absorbs edge and rasterisation differences).
  int radius = 1;
  // The case passes while at most this many pixels fail; < 0 means scaled by area
  // from `failing_per_256k` (failing pixels allowed per 512x512).
  long max_failing = -1;
  double failing_per_256k = 16.0;

  long allowed_failing(int width, int height) const;
};

// Named profiles: exact, strict, default, lenient.
bool tolerance_profile(const std::string& name, Tolerance& out);
std::vector<std::string> tolerance_profile_names();

}  // namespace sc
