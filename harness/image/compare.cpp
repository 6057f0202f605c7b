#include "image/compare.h"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <sstream>

#include "image/image_io.h"

namespace sc {
namespace {

bool same_class(float a, float b) {
  if (std::isnan(a)) return std::isnan(b);
  if (std::isinf(a)) return std::isinf(b) && std::signbit(a) == std::signbit(b);
  return false;
}

std::string pixel_text(const Image& img, int x, int y) {
  std::ostringstream os;
  os << '(';
  for (int c = 0; c < img.channels; ++c) os << (c ? ", " : "") << img.at(x, y, c);
  os << ')';
  return os.str();
}

class Gate {
 public:
  Gate(const Image& r, const Image& g, const Tolerance& t) : r_(r), g_(g), t_(t) {}

  double limit(float golden) const {
    return std::max(t_.threshold, t_.relative * std::fabs(static_cast<double>(golden)));
  }

  // Every channel of a(x, y) within the threshold of b(bx, by)?
  bool matches(const Image& a, int x, int y, const Image& b, int bx, int by) const {
    for (int c = 0; c < a.channels; ++c) {
      float va = a.at(x, y, c), vb = b.at(bx, by, c);
      if (same_class(va, vb)) continue;
      double d = std::fabs(static_cast<double>(va) - vb);
      if (!(d <= limit(&a == &g_ ? va : vb))) return false;  // NaN-safe
    }
    return true;
  }

  // |a - b| of one channel as the comparator sees it: 0 for the same non-finite class, inf for NaN.
  static double channel_diff(float a, float g) {
    double d = same_class(a, g) ? 0.0 : std::fabs(static_cast<double>(a) - g);
    return std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
  }

  // A pixel that differs fails unless a pixel within the radius matches, both ways.
  bool fails(int x, int y) const { return !matched_nearby(r_, x, y, g_) || !matched_nearby(g_, x, y, r_); }

  bool matched_nearby(const Image& a, int x, int y, const Image& b) const {
    for (int dy = -t_.radius; dy <= t_.radius; ++dy)
      for (int dx = -t_.radius; dx <= t_.radius; ++dx) {
        int bx = x + dx, by = y + dy;
        if (bx < 0 || by < 0 || bx >= b.width || by >= b.height) continue;
        if (matches(a, x, y, b, bx, by)) return true;
      }
    return false;
  }

 private:
  const Image& r_;
  const Image& g_;
  const Tolerance& t_;
};

}  // namespace

bool is_constant(const Image& img) {
  if (img.pixels.empty()) return true;
  const size_t n = img.channels;
  for (size_t i = n; i < img.pixels.size(); i += n)
    if (std::memcmp(&img.pixels[i], &img.pixels[0], n * sizeof(float)) != 0) return false;
  return true;
}

Comparison compare_images(const Image& render, const Image& golden, const Tolerance& tol, bool golden_is_8bit) {
  Comparison out;
  CompareMetrics& m = out.metrics;
  if (render.width != golden.width || render.height != golden.height) {
    out.message = "size mismatch: render is " + std::to_string(render.width) + "x" + std::to_string(render.height) +
                  ", golden is " + std::to_string(golden.width) + "x" + std::to_string(golden.height);
    return out;
  }
  if (render.channels != golden.channels) {
    out.message = "channel mismatch: render has " + std::to_string(render.channels) + " channels, golden has " +
                  std::to_string(golden.channels);
    return out;
  }
  const int W = render.width, H = render.height, C = render.channels;
  m.allowed_failing = tol.allowed_failing(W, H);

  // Non-finite values first: OIIO's own compare reports NaN as "no failure".
  // One linear pass over the floats; the per-pixel search only runs when it finds some.
  bool all_finite = true;
  for (float v : render.pixels) all_finite &= std::isfinite(v);
  if (!all_finite) {
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        bool bad = false;
        for (int c = 0; c < C; ++c) {
          float v = render.at(x, y, c);
          if (!std::isfinite(v) && !same_class(v, golden.at(x, y, c))) bad = true;
        }
        if (bad && m.nonfinite_pixels++ == 0) {
          m.first_nonfinite_x = x;
          m.first_nonfinite_y = y;
        }
      }
  }
  if (m.nonfinite_pixels > 0) {
    out.outcome = CompareOutcome::nonfinite;
    out.message = std::to_string(m.nonfinite_pixels) + " pixel" + (m.nonfinite_pixels == 1 ? "" : "s") +
                  " of the render are NaN or Inf (first at x=" + std::to_string(m.first_nonfinite_x) +
                  ", y=" + std::to_string(m.first_nonfinite_y) + ": " +
                  pixel_text(render, m.first_nonfinite_x, m.first_nonfinite_y) + ")";
    out.compared = render;
    return out;
  }

  if (is_constant(golden)) {
    out.message = "the golden is blank (every pixel is " + pixel_text(golden, 0, 0) +
                  "): a constant image cannot tell a right shader from a wrong one";
    return out;
  }
  // The common case in CI: identical to the golden. Checked without building the
  // quantised copy (a 1 MB allocation costs more than the comparison itself).
  bool identical = true;
  const size_t n = render.pixels.size();
  if (golden_is_8bit) {
    const float* table = quantize_8bit_table();
    for (size_t i = 0; i < n && identical; ++i)
      identical = table[quantize_8bit_code(render.pixels[i])] == golden.pixels[i];
  } else {
    identical = std::memcmp(render.pixels.data(), golden.pixels.data(), n * sizeof(float)) == 0;
  }
  // Identical to a golden that is not blank: the render is not blank either.
  if (identical) {
    out.outcome = CompareOutcome::pass;
    out.exact = true;
    m.psnr = std::numeric_limits<double>::infinity();
    out.message = "identical";
    return out;
  }
  out.compared = golden_is_8bit ? quantize_8bit(render) : render;
  const Image& r = out.compared;
  if (is_constant(r)) {
    out.outcome = CompareOutcome::fail;
    out.message = "the render is blank (every pixel is " + pixel_text(r, 0, 0) + ")";
  }

  Gate gate(r, golden, tol);
  double sum_sq = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool differs = false;
      for (int c = 0; c < C; ++c) {
        float a = r.at(x, y, c), g = golden.at(x, y, c);
        // A finite render under a NaN golden: no number, so the largest difference
        // (NaN would reset the running maximum and hide the larger ones before it).
        double d = Gate::channel_diff(a, g);
        if (std::isfinite(d)) sum_sq += d * d;
        if (!(d <= m.max_error)) {  // also catches inf in the golden
          m.max_error = d;
          m.max_x = x;
          m.max_y = y;
          m.max_channel = c;
        }
        if (!(d <= gate.limit(g))) differs = true;
      }
      if (!differs) continue;
      ++m.differing_pixels;
      if (gate.fails(x, y)) ++m.failing_pixels;
    }
  m.rmse = std::sqrt(sum_sq / (static_cast<double>(W) * H * C));
  m.psnr = m.rmse > 0 ? 20.0 * std::log10(1.0 / m.rmse) : std::numeric_limits<double>::infinity();

  if (out.outcome == CompareOutcome::fail) return out;  // blank render
  std::ostringstream os;
  os << m.failing_pixels << " pixel" << (m.failing_pixels == 1 ? "" : "s") << " differ (allowed "
     << m.allowed_failing << "); max error " << m.max_error << " at x=" << m.max_x << ", y=" << m.max_y
     << ", channel " << "RGBA"[m.max_channel < 0 ? 0 : m.max_channel];
  out.message = os.str();
  out.outcome = m.failing_pixels <= m.allowed_failing ? CompareOutcome::pass : CompareOutcome::fail;
  return out;
}

std::vector<PixelState> pixel_states(const Image& compared, const Image& golden, const Tolerance& tol) {
  std::vector<PixelState> out;
  if (compared.width != golden.width || compared.height != golden.height || compared.channels != golden.channels)
    return out;
  const int W = golden.width, H = golden.height, C = golden.channels;
  out.assign(static_cast<size_t>(W) * H, PixelState::within);
  Gate gate(compared, golden, tol);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool differs = false;
      for (int c = 0; c < C && !differs; ++c) {
        float g = golden.at(x, y, c);
        differs = !(Gate::channel_diff(compared.at(x, y, c), g) <= gate.limit(g));
      }
      if (differs) out[static_cast<size_t>(y) * W + x] = gate.fails(x, y) ? PixelState::failing : PixelState::forgiven;
    }
  return out;
}

Image mask_image(const std::vector<PixelState>& states, const Image& golden) {
  Image out(golden.width, golden.height, 4, 1.0f);
  if (states.size() != static_cast<size_t>(golden.width) * golden.height) return out;
  for (int y = 0; y < golden.height; ++y)
    for (int x = 0; x < golden.width; ++x) {
      float rgb[3];
      switch (states[static_cast<size_t>(y) * golden.width + x]) {
        case PixelState::failing: rgb[0] = 1.0f, rgb[1] = 0.0f, rgb[2] = 0.0f; break;
        case PixelState::forgiven: rgb[0] = 1.0f, rgb[1] = 0.75f, rgb[2] = 0.0f; break;
        case PixelState::within: {
          float l = 0;
          if (golden.channels >= 3) {
            l = 0.2126f * golden.at(x, y, 0) + 0.7152f * golden.at(x, y, 1) + 0.0722f * golden.at(x, y, 2);
          } else {
            l = golden.at(x, y, 0);
          }
          if (!std::isfinite(l)) l = 0;
          l = 0.08f + 0.25f * std::min(std::max(l, 0.0f), 1.0f);
          rgb[0] = rgb[1] = rgb[2] = l;
          break;
        }
      }
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = rgb[c];
    }
  return out;
}

}  // namespace sc
