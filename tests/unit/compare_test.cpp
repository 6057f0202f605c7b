// The comparator on synthetic images, and image I/O round trips (real renders:
// render_compare_test.cpp).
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
#include "compare_util.h"

namespace fs = std::filesystem;
using namespace sc;
using sc_test::dump;
using sc_test::TempDir;
using namespace sc_test;

namespace {

TEST(Compare, IdenticalImagesPassExactly) {
  Image g = gradient(32, 32);
  Comparison c = cmp(g, g);
  EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);
  EXPECT_TRUE(c.exact);
  EXPECT_EQ(c.metrics.failing_pixels, 0);
  EXPECT_EQ(c.metrics.max_error, 0);
  EXPECT_TRUE(std::isinf(c.metrics.psnr));
  // Under the exact profile too.
  Tolerance exact;
  ASSERT_TRUE(tolerance_profile("exact", exact));
  c = cmp(g, g, false, exact);
  EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);
  EXPECT_TRUE(c.exact);
}

TEST(Compare, FloatRenderAgainstItsOwnPngGoldenIsExact) {
  Image r = gradient(40, 24);
  Image golden = quantize_8bit(r);
  ASSERT_FALSE(same_bits(r, golden));  // the render itself is not 8-bit
  Comparison c = cmp(r, golden, true);
  EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);
  EXPECT_TRUE(c.exact);
  // Less than half a step off still rounds to the same bytes.
  Image nudged = r;
  for (size_t i = 0; i < nudged.pixels.size(); i += 4) nudged.pixels[i] += 0.0015f * ((i / 4) % 2 ? 1 : -1);
  c = cmp(nudged, golden, true);
  EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);
}

void expect_nonfinite(const Image& r, const Image& g, long count, int first_x, int first_y, bool png) {
  Comparison c = cmp(r, g, png);
  EXPECT_EQ(c.outcome, CompareOutcome::nonfinite) << describe(c);
  EXPECT_EQ(c.metrics.nonfinite_pixels, count);
  EXPECT_EQ(c.metrics.first_nonfinite_x, first_x);
  EXPECT_EQ(c.metrics.first_nonfinite_y, first_y);
  EXPECT_NE(c.message.find("NaN or Inf"), std::string::npos) << c.message;
  // Never a pass, however lenient the tolerance.
  Tolerance loose;
  loose.threshold = 1e9;
  loose.radius = 3;
  loose.max_failing = 1000000;
  EXPECT_EQ(compare_images(r, g, loose, png).outcome, CompareOutcome::nonfinite);
}

TEST(Compare, OneTwoAndThreeNaNPixelsAreNonfinite) {
  Image g = gradient(32, 32);
  const int xs[] = {5, 20, 31}, ys[] = {3, 3, 30}, cs[] = {0, 3, 1};
  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE(std::to_string(n) + " NaN pixels");
    Image r = g;
    for (int i = 0; i < n; ++i) r.at(xs[i], ys[i], cs[i]) = kNaN;
    expect_nonfinite(r, g, n, 5, 3, false);
    expect_nonfinite(r, quantize_8bit(g), n, 5, 3, true);
  }
}

TEST(Compare, NaNInEveryChannelOfOnePixelCountsOnce) {
  Image g = gradient(16, 16);
  Image r = g;
  for (int c = 0; c < 4; ++c) r.at(7, 9, c) = -kNaN;
  expect_nonfinite(r, g, 1, 7, 9, false);
}

TEST(Compare, PlusAndMinusInfinityAreNonfinite) {
  Image g = gradient(16, 16);
  Image r = g;
  r.at(2, 1, 0) = kInf;
  expect_nonfinite(r, g, 1, 2, 1, false);
  expect_nonfinite(r, quantize_8bit(g), 1, 2, 1, true);
  r = g;
  r.at(15, 15, 2) = -kInf;
  expect_nonfinite(r, g, 1, 15, 15, false);
  expect_nonfinite(r, quantize_8bit(g), 1, 15, 15, true);
}

TEST(Compare, NaNAtTheSamePixelOfAFloatGoldenIsAccepted) {
  Image g = gradient(16, 16);
  g.at(4, 6, 0) = kNaN;
  Image r = g;
  Comparison c = cmp(r, g);
  EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);
  EXPECT_EQ(c.metrics.nonfinite_pixels, 0);
  // Another NaN (sign bit set, as some drivers write it) is the same class of value.
  r.at(4, 6, 0) = -kNaN;
  c = cmp(r, g);
  EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);
  EXPECT_FALSE(c.exact);
  EXPECT_EQ(c.metrics.failing_pixels, 0);
  EXPECT_EQ(c.metrics.max_error, 0);
}

TEST(Compare, NonfiniteOfAnotherClassOrChannelIsNotAccepted) {
  Image g = gradient(16, 16);
  g.at(4, 6, 0) = kNaN;
  g.at(8, 8, 1) = kInf;
  Image r = g;
  r.at(4, 6, 0) = 0.5f;  // finite where the golden is NaN: compared as a difference below
  r.at(4, 6, 1) = kNaN;  // NaN in a channel where the golden is finite
  expect_nonfinite(r, g, 1, 4, 6, false);
  r = g;
  r.at(8, 8, 1) = -kInf;  // -inf where the golden has +inf
  expect_nonfinite(r, g, 1, 8, 8, false);
  r.at(8, 8, 1) = kNaN;  // NaN where the golden has inf
  expect_nonfinite(r, g, 1, 8, 8, false);
  r.at(8, 8, 1) = kInf;  // the same class again
  EXPECT_EQ(cmp(r, g).outcome, CompareOutcome::pass);
}

TEST(Compare, SizeMismatchIsAnError) {
  Comparison c = cmp(gradient(16, 16), gradient(16, 17));
  EXPECT_EQ(c.outcome, CompareOutcome::error) << describe(c);
  EXPECT_NE(c.message.find("size mismatch"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("16x17"), std::string::npos) << c.message;
  c = cmp(gradient(17, 16), gradient(16, 16), true);
  EXPECT_EQ(c.outcome, CompareOutcome::error) << describe(c);
}

TEST(Compare, ChannelMismatchIsAnError) {
  Image g3(16, 16, 3);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int ch = 0; ch < 3; ++ch) g3.at(x, y, ch) = gradient(16, 16).at(x, y, ch);
  Comparison c = cmp(gradient(16, 16), g3);
  EXPECT_EQ(c.outcome, CompareOutcome::error) << describe(c);
  EXPECT_NE(c.message.find("channel mismatch"), std::string::npos) << c.message;
}

TEST(Compare, AlphaOnlyChangeFails) {
  Image g = gradient(64, 64);
  Image r = g;
  for (int y = 10; y < 30; ++y)
    for (int x = 10; x < 30; ++x) r.at(x, y, 3) = 0.5f;
  Comparison c = cmp(r, g);
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
  EXPECT_EQ(c.metrics.max_channel, 3);
  EXPECT_NEAR(c.metrics.max_error, 0.5, 1e-6);
  EXPECT_EQ(c.metrics.failing_pixels, 20 * 20);  // no golden pixel has that alpha
  c = cmp(r, quantize_8bit(g), true);
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
}

TEST(Compare, BlankRenderFails) {
  Image g = gradient(32, 32);
  Image blank(32, 32, 4, 0.0f);
  for (size_t i = 3; i < blank.pixels.size(); i += 4) blank.pixels[i] = 1.0f;
  Comparison c = cmp(blank, g);
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
  EXPECT_NE(c.message.find("blank"), std::string::npos) << c.message;
  // Even when a lenient tolerance would let every pixel through.
  Tolerance loose;
  loose.threshold = 2.0;
  c = compare_images(blank, g, loose, false);
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
}

TEST(Compare, BlankGoldenIsAnError) {
  Image blank(32, 32, 4, 0.25f);
  Comparison c = cmp(gradient(32, 32), blank);
  EXPECT_EQ(c.outcome, CompareOutcome::error) << describe(c);
  EXPECT_NE(c.message.find("blank"), std::string::npos) << c.message;
  // A blank render of a blank golden is no pass either.
  c = cmp(blank, blank);
  EXPECT_EQ(c.outcome, CompareOutcome::error) << describe(c);
}

// ---------------------------------------------------------------- synthetic: metrics

// 8x8, channel 0 = x/8, channel 1 = y/8: neighbours differ by 0.125, far above
// the threshold, so a changed pixel is never forgiven by its neighbourhood.
Image steps8() {
  Image img(8, 8, 4);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      img.at(x, y, 0) = x / 8.0f;
      img.at(x, y, 1) = y / 8.0f;
      img.at(x, y, 2) = 0.25f;
      img.at(x, y, 3) = 1.0f;
    }
  return img;
}

TEST(Compare, MetricsOnAHandMadeExample) {
  Image g = steps8();
  Image r = g;
  r.at(5, 2, 1) += 0.5f;   // 0.25 -> 0.75
  r.at(1, 6, 0) -= 0.25f;  // 0.125 -> -0.125
  Comparison c = cmp(r, g);
  const CompareMetrics& m = c.metrics;
  EXPECT_EQ(m.max_error, 0.5);
  EXPECT_EQ(m.max_x, 5);
  EXPECT_EQ(m.max_y, 2);
  EXPECT_EQ(m.max_channel, 1);
  EXPECT_EQ(m.differing_pixels, 2);
  EXPECT_EQ(m.failing_pixels, 2);
  EXPECT_EQ(m.allowed_failing, 2);  // the floor for small images
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt((0.25 + 0.0625) / (8 * 8 * 4)));
  EXPECT_NEAR(m.psnr, 20 * std::log10(1 / m.rmse), 1e-9);
  EXPECT_EQ(m.nonfinite_pixels, 0);
  EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);  // 2 <= 2
  EXPECT_NE(c.message.find("x=5, y=2, channel G"), std::string::npos) << c.message;

  Tolerance none;
  none.max_failing = 1;
  c = cmp(r, g, false, none);
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
  EXPECT_EQ(c.metrics.allowed_failing, 1);
}

TEST(Compare, MaxErrorIsNotLostAfterANaNInTheGolden) {
  // A NaN golden pixel under a finite render gives no number; the largest
  // finite difference before it must still be the one reported.
  Image g = steps8();
  g.at(6, 6, 2) = kNaN;
  Image r = g;
  r.at(6, 6, 2) = 0.25f;
  r.at(1, 1, 0) += 0.5f;  // scanned before (6, 6)
  r.at(7, 7, 1) += 0.1f;  // scanned after
  Comparison c = cmp(r, g);
  EXPECT_TRUE(c.metrics.max_error >= 0.5 || std::isinf(c.metrics.max_error)) << describe(c);
  EXPECT_GE(c.metrics.failing_pixels, 2) << describe(c);
}

TEST(Compare, PositionToleranceAbsorbsAOnePixelEdgeShiftOnly) {
  auto edge = [](int at) {
    Image img(32, 32, 4);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        float v = x >= at ? 1.0f : 0.0f;
        img.at(x, y, 0) = img.at(x, y, 1) = img.at(x, y, 2) = v;
        img.at(x, y, 3) = 1.0f;
      }
    return img;
  };
  Image g = edge(16);
  Comparison c = cmp(edge(17), g);
  EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);
  EXPECT_EQ(c.metrics.differing_pixels, 32);
  EXPECT_EQ(c.metrics.failing_pixels, 0);

  Tolerance r0;
  r0.radius = 0;
  c = cmp(edge(17), g, false, r0);
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
  EXPECT_EQ(c.metrics.failing_pixels, 32);

  c = cmp(edge(18), g);  // two pixels: a real transform error
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
  EXPECT_EQ(c.metrics.failing_pixels, 64);
  c = cmp(edge(14), g);
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
}

TEST(Compare, RelativeToleranceForHdrValues) {
  Image g = gradient(16, 16);
  for (int y = 4; y < 12; ++y)
    for (int x = 4; x < 12; ++x) g.at(x, y, 0) = 10.0f;
  Image r = g;
  for (int y = 4; y < 12; ++y)
    for (int x = 4; x < 12; ++x) r.at(x, y, 0) = 10.3f;
  Tolerance t;
  t.relative = 0.05;
  EXPECT_EQ(cmp(r, g, false, t).outcome, CompareOutcome::pass);
  t.relative = 0.01;
  Comparison c = cmp(r, g, false, t);
  EXPECT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
}

TEST(Compare, IsConstant) {
  EXPECT_TRUE(is_constant(Image()));
  EXPECT_TRUE(is_constant(Image(1, 1, 4, 0.3f)));
  EXPECT_TRUE(is_constant(Image(9, 7, 4, 0.3f)));
  Image img(9, 7, 4, 0.3f);
  img.at(8, 6, 3) = 0.31f;  // the last channel of the last pixel
  EXPECT_FALSE(is_constant(img));
  Image one(4, 4, 1, 0.0f);
  one.at(1, 0, 0) = 1.0f;
  EXPECT_FALSE(is_constant(one));
  // Pixels that differ from each other only across channels are still different.
  Image swapped(2, 1, 2);
  swapped.pixels = {0.0f, 1.0f, 1.0f, 0.0f};
  EXPECT_FALSE(is_constant(swapped));
}

// ---------------------------------------------------------------- quantize and image I/O

TEST(ImageIo, Quantize8bit) {
  Image img(8, 1, 1);
  img.pixels = {0.5f, -1.0f, 2.0f, kNaN, kInf, -kInf, 0.2f, 1.0f / 510.0f - 1e-6f};
  Image q = quantize_8bit(img);
  // The float a decoded PNG holds for each 8-bit code.
  const float* table = quantize_8bit_table();
  for (int k = 0; k < 256; ++k) ASSERT_NEAR(table[k], k / 255.0f, 1e-6f) << "code " << k;
  EXPECT_EQ(table[0], 0.0f);
  EXPECT_EQ(table[255], 1.0f);
  EXPECT_EQ(q.pixels[0], table[128]);
  EXPECT_EQ(q.pixels[1], 0.0f);
  EXPECT_EQ(q.pixels[2], 1.0f);
  EXPECT_EQ(q.pixels[3], 0.0f);  // NaN -> 0
  EXPECT_EQ(q.pixels[4], 1.0f);
  EXPECT_EQ(q.pixels[5], 0.0f);
  EXPECT_EQ(q.pixels[6], table[51]);
  EXPECT_EQ(q.pixels[7], 0.0f);
  EXPECT_TRUE(same_bits(quantize_8bit(q), q));  // idempotent
  EXPECT_EQ(q.width, 8);
  EXPECT_EQ(q.channels, 1);
}

// Opaque, with values outside [0,1], NaN and infinities in the colour channels.
Image io_test_image() {
  Image img = gradient(23, 11);  // odd sizes catch stride mistakes
  img.at(0, 0, 0) = 1.7f;        // above 1
  img.at(1, 0, 1) = -0.4f;       // negative
  img.at(2, 0, 2) = kNaN;
  img.at(3, 0, 0) = kInf;
  img.at(4, 0, 1) = -kInf;
  img.at(5, 0, 0) = 0.123456789f;
  return img;
}

void expect_png_round_trip(const Image& img) {
  TempDir dir;
  std::string path = dir.str("x.png"), err;
  ASSERT_TRUE(write_image(path, img, err)) << err;
  Image back;
  ASSERT_TRUE(read_image(path, back, err)) << err;
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.height, img.height);
  EXPECT_EQ(back.channels, img.channels);
  Image want = quantize_8bit(img);
  ASSERT_EQ(back.pixels.size(), want.pixels.size());
  for (size_t i = 0; i < want.pixels.size(); ++i)
    ASSERT_EQ(back.pixels[i], want.pixels[i]) << "at float " << i << " (pixel " << i / img.channels << ", channel "
                                              << i % img.channels << "), written " << img.pixels[i];
  // The render a PNG golden was made from compares as identical with it.
  if (std::all_of(img.pixels.begin(), img.pixels.end(), [](float v) { return std::isfinite(v); })) {
    Comparison c = compare_images(img, back, Tolerance{}, true);
    EXPECT_EQ(c.outcome, CompareOutcome::pass) << describe(c);
    EXPECT_TRUE(c.exact) << describe(c);
  }
}

TEST(ImageIo, PngRoundTripEqualsQuantize8bit) {
  expect_png_round_trip(io_test_image());
  expect_png_round_trip(gradient(37, 5));
}

TEST(ImageIo, PngRoundTripWithTranslucentAlpha) {
  Image img = gradient(23, 11);
  for (int x = 0; x < 23; ++x) img.at(x, 5, 3) = 0.25f + x / 44.0f;  // alpha 0.25 .. 0.75 on one row
  expect_png_round_trip(img);
}

TEST(ImageIo, ExrRoundTripIsExactIncludingNaNAndInf) {
  TempDir dir;
  Image img = io_test_image();
  std::string path = dir.str("x.exr"), err;
  ASSERT_TRUE(write_image(path, img, err)) << err;
  Image back;
  ASSERT_TRUE(read_image(path, back, err)) << err;
  ASSERT_EQ(back.width, img.width);
  ASSERT_EQ(back.height, img.height);
  ASSERT_EQ(back.channels, img.channels);
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    if (std::isnan(img.pixels[i])) {
      EXPECT_TRUE(std::isnan(back.pixels[i])) << "at float " << i;
    } else {
      uint32_t a, b;
      std::memcpy(&a, &img.pixels[i], 4);
      std::memcpy(&b, &back.pixels[i], 4);
      EXPECT_EQ(a, b) << "at float " << i << ": " << img.pixels[i] << " vs " << back.pixels[i];
    }
  }
}

TEST(ImageIo, ExrWritesAreReproducible) {
  TempDir dir;
  Image img = io_test_image();
  std::string a = dir.str("a.exr"), b = dir.str("b.exr"), err;
  ASSERT_TRUE(write_image(a, img, err)) << err;
  // Let the wall clock move on: a time stamp in the file would now differ.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  ASSERT_TRUE(write_image(b, img, err)) << err;
  std::string ba = sc_test::read_all(a), bb = sc_test::read_all(b);
  ASSERT_FALSE(ba.empty());
  EXPECT_TRUE(ba == bb) << "two EXR writes of the same image differ (" << ba.size() << " vs " << bb.size()
                        << " bytes)";
  std::string pa = dir.str("a.png"), pb = dir.str("b.png");
  ASSERT_TRUE(write_image(pa, img, err)) << err;
  ASSERT_TRUE(write_image(pb, img, err)) << err;
  EXPECT_TRUE(sc_test::read_all(pa) == sc_test::read_all(pb));
}

TEST(ImageIo, WritesLeaveNoTemporaryFiles) {
  TempDir dir;
  std::string err;
  ASSERT_TRUE(write_image(dir.str("a.png"), gradient(8, 8), err)) << err;
  ASSERT_TRUE(write_image(dir.str("a.exr"), gradient(8, 8), err)) << err;
  ASSERT_TRUE(write_image(dir.str("a.exr"), gradient(9, 9), err)) << err;  // replaces
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a.exr", "a.png"}));
  Image back;
  ASSERT_TRUE(read_image(dir.str("a.exr"), back, err)) << err;
  EXPECT_EQ(back.width, 9);
}

TEST(ImageIo, WriteToJpgFailsWithAMessage) {
  TempDir dir;
  std::string path = dir.str("x.jpg"), err;
  EXPECT_FALSE(write_image(path, gradient(8, 8), err));
  EXPECT_NE(err.find(".png or .exr"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(ImageIo, WriteIntoMissingFolderFails) {
  TempDir dir;
  std::string err;
  EXPECT_FALSE(write_image(dir.str("no/such/x.png"), gradient(8, 8), err));
  EXPECT_FALSE(err.empty());
}

TEST(ImageIo, ReadMissingFileFails) {
  TempDir dir;
  Image img;
  std::string err;
  EXPECT_FALSE(read_image(dir.str("none.png"), img, err));
  EXPECT_NE(err.find("none.png"), std::string::npos) << err;
}

TEST(ImageIo, FormatOfPath) {
  EXPECT_EQ(image_format_of("a/b.png"), ImageFormat::png);
  EXPECT_EQ(image_format_of("a/b.PNG"), ImageFormat::png);
  EXPECT_EQ(image_format_of("b.exr"), ImageFormat::exr);
  EXPECT_EQ(image_format_of("b.jpg"), ImageFormat::unknown);
  EXPECT_EQ(image_format_of("png"), ImageFormat::unknown);
}

}  // namespace
