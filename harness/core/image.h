// An image in memory: float RGBA (or fewer channels), rows top to bottom.
// Plain data so that the renderer, the comparator and the tests can share it
// without any of them depending on OpenImageIO.
#pragma once
#include <cstddef>
#include <vector>

namespace sc {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<float> pixels;  // width * height * channels, row 0 is the top row

  Image() = default;
  Image(int w, int h, int c = 4, float fill = 0.0f)
      : width(w), height(h), channels(c), pixels(static_cast<size_t>(w) * h * c, fill) {}

  bool empty() const { return pixels.empty(); }
  float& at(int x, int y, int c) { return pixels[(static_cast<size_t>(y) * width + x) * channels + c]; }
  float at(int x, int y, int c) const { return pixels[(static_cast<size_t>(y) * width + x) * channels + c]; }
};

}  // namespace sc
