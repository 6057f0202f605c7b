// The comparator variants the sweep measures, all against an 8-bit (PNG) golden:
//   exact      every pixel identical after quantisation (Tolerance profile "exact");
//   threshold  a channel may differ by 2.5/255, no position tolerance (radius 0),
//              failing pixels up to the default budget;
//   position   threshold plus position tolerance r = 1 (the shipped default profile);
//   rmse       a global gate written here: RMSE over RGB <= 1/255 (what quantisation
//              noise alone never exceeds), NaN/Inf failing.
// Any non-finite pixel fails every variant (compare_images's own rule; rmse checks it first).
#pragma once
#include <string>
#include <vector>

#include "core/image.h"

namespace sc {

enum class ComparatorKind { exact, threshold, position, rmse };

struct ComparatorVerdict {
  bool pass = false;
  double ms = 0;  // time the comparison took
};

const std::vector<ComparatorKind>& all_comparators();
const char* comparator_name(ComparatorKind k);
bool parse_comparator(const std::string& name, ComparatorKind& out);

constexpr double kRmseGate = 1.0 / 255.0;

// `golden` holds decoded 8-bit values; `render` is the float render.
ComparatorVerdict run_comparator(ComparatorKind k, const Image& render, const Image& golden);

// RMSE over the RGB channels of the quantised render against the golden; +inf when
// sizes differ or a pixel is not finite.
double rmse_8bit(const Image& render, const Image& golden);

}  // namespace sc
