// Helpers shared by the comparator tests (compare_test.cpp, render_compare_test.cpp).
#pragma once
#include <gtest/gtest.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>
#include "cases/case_loader.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "render/uniform_binder.h"
#include "test_util.h"

namespace sc_test {
using namespace sc;


const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

inline const char* outcome_name(CompareOutcome o) {
  switch (o) {
    case CompareOutcome::pass: return "pass";
    case CompareOutcome::fail: return "fail";
    case CompareOutcome::nonfinite: return "nonfinite";
    case CompareOutcome::error: return "error";
  }
  return "?";
}

inline std::string describe(const Comparison& c) {
  const CompareMetrics& m = c.metrics;
  return std::string(outcome_name(c.outcome)) + ": " + c.message + " [failing " + std::to_string(m.failing_pixels) +
         ", differing " + std::to_string(m.differing_pixels) + ", allowed " + std::to_string(m.allowed_failing) +
         ", max " + std::to_string(m.max_error) + "]";
}

// A smooth, non-constant test image: red grows to the right, green downwards.
inline Image gradient(int w, int h) {
  Image img(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      img.at(x, y, 0) = static_cast<float>(x) / (w - 1);
      img.at(x, y, 1) = static_cast<float>(y) / (h - 1);
      img.at(x, y, 2) = 0.25f;
      img.at(x, y, 3) = 1.0f;
    }
  return img;
}

inline bool same_bits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

inline Comparison cmp(const Image& r, const Image& g, bool png = false, const Tolerance& t = Tolerance{}) {
  return compare_images(r, g, t, png);
}

// ---------------------------------------------------------------- synthetic: verdicts

}  // namespace sc_test
