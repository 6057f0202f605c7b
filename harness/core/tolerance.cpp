#include "core/tolerance.h"

#include <cmath>

namespace sc {

long Tolerance::allowed_failing(int width, int height) const {
  if (max_failing >= 0) return max_failing;
  double area = static_cast<double>(width) * height;
  // Never fewer than 2: even tiny renders have a silhouette that can flip a pixel.
  return std::max(2L, static_cast<long>(std::ceil(area * failing_per_256k / (512.0 * 512.0))));
}

bool tolerance_profile(const std::string& name, Tolerance& out) {
  Tolerance t;
  t.profile = name;
  if (name == "exact") {
    t.threshold = 0; t.radius = 0; t.max_failing = 0;
  } else if (name == "strict") {
    t.threshold = 1.5 / 255.0; t.radius = 0; t.max_failing = 0;
  } else if (name == "default") {
    // Defaults as constructed: see docs/COMPARISON.md for the measurements behind them.
  } else if (name == "lenient") {
    t.threshold = 4.5 / 255.0; t.radius = 1; t.failing_per_256k = 64.0;
  } else {
    return false;
  }
  out = t;
  return true;
}

std::vector<std::string> tolerance_profile_names() { return {"exact", "strict", "default", "lenient"}; }

}  // namespace sc
