// Comparing a render with its golden (docs/COMPARISON.md explains each step):
//  1. sizes and channel counts must match (else: error);
//  2. NaN / Inf in the render is its own verdict, never a pass, unless the
//     golden (EXR) holds the same class of value at that pixel;
//  3. a constant render never passes and a constant golden is an error;
//  4. identical pixels pass at once;
//  5. otherwise a pixel fails when some channel differs by more than the
//     threshold and no pixel within `radius` of it in the other image matches
//     (checked both ways); the case passes while failing pixels <= the limit.
// For PNG goldens the render is quantised exactly as a PNG golden stores it, so
// rounding alone never fails a case.
#pragma once
#include <limits>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/tolerance.h"

namespace sc {

struct CompareMetrics {
  double max_error = 0;          // largest |render - golden| over all channels
  int max_x = -1, max_y = -1, max_channel = -1;
  long differing_pixels = 0;     // some channel above the threshold
  long failing_pixels = 0;       // differing and not forgiven by position tolerance
  long allowed_failing = 0;
  double rmse = 0;
  double psnr = std::numeric_limits<double>::infinity();  // peak 1.0
  long nonfinite_pixels = 0;
  int first_nonfinite_x = -1, first_nonfinite_y = -1;
};

enum class CompareOutcome { pass, fail, nonfinite, error };

struct Comparison {
  CompareOutcome outcome = CompareOutcome::error;
  std::string message;
  bool exact = false;
  CompareMetrics metrics;
  Image compared;                // the render as compared (quantised for PNG goldens); empty when exact
};

Comparison compare_images(const Image& render, const Image& golden, const Tolerance& tol, bool golden_is_8bit);

// The comparator's decision for each pixel, row-major: the very test that counts
// CompareMetrics::failing_pixels (step 5 above), for reports that draw which pixels
// broke the tolerance. `compared` is Comparison::compared (the render as compared).
enum class PixelState : unsigned char {
  within,    // every channel within the threshold
  forgiven,  // differs, but matches a pixel within `radius` both ways (not counted)
  failing,   // differs and not forgiven: counts against the limit
};
// Empty when the sizes or channel counts differ.
std::vector<PixelState> pixel_states(const Image& compared, const Image& golden, const Tolerance& tol);

// A picture of those states: failing pixels red, forgiven ones amber, the rest the
// golden's luminance dimmed to a dark grey so the failures can be placed on the cube.
Image mask_image(const std::vector<PixelState>& states, const Image& golden);

// True when every pixel equals the first one (a blank or constant image).
bool is_constant(const Image& img);

}  // namespace sc
