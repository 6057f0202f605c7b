// The one rule for which golden a render is checked against (run, bless, grade,
// mutate, sweep): candidates in order, first pass wins, else the closest.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "image/image_io.h"
#include "run/batch.h"
#include "run/golden_match.h"

namespace fs = std::filesystem;

namespace sc {
namespace {

Image ramp(int w, int h, float k) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      img.at(x, y, 0) = k * x / (w - 1.0f);
      img.at(x, y, 1) = k * y / (h - 1.0f);
      img.at(x, y, 2) = 0.25f;
      img.at(x, y, 3) = 1.0f;
    }
  return img;
}

// `n` pixels of `base` made wrong.
Image with_bad_pixels(Image base, int n) {
  for (int i = 0; i < n; ++i) base.at(i % base.width, (i / base.width) * 3 % base.height, 2) = 1.0f;
  return base;
}

TEST(GoldenCandidates, RendererKeyedAlternatesFirstThenMainThenTheRest) {
  CaseSpec spec;
  spec.golden = "g/main.png";
  spec.alternates = {{"g/any.png", "", {5, 3}}, {"g/soft.exr", "softpipe", {6, 3}}, {"g/gpu.png", "NVIDIA", {7, 3}}};
  auto c = golden_candidates(spec, "softpipe; 3.3 (Core Profile) Mesa 22.3.6");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].path, "g/soft.exr");
  EXPECT_EQ(c[0].label, "alt2");
  EXPECT_FALSE(c[0].is8);
  EXPECT_EQ(c[1].path, "g/main.png");
  EXPECT_EQ(c[1].label, "");
  EXPECT_EQ(c[2].path, "g/any.png");
  EXPECT_EQ(c[2].pos.line, 5);
  EXPECT_TRUE(golden_candidates(CaseSpec{}, "x").empty());
}

TEST(MatchImages, FirstPassWinsElseFewestFailingPixelsElseError) {
  Tolerance t;
  t.max_failing = 0;
  Image render = ramp(32, 32, 1.0f);
  Image far = with_bad_pixels(render, 40), near = with_bad_pixels(render, 5), other_size = ramp(16, 16, 1.0f);
  // fail(40), fail(5), pass: the pass wins, and the search stops there.
  GoldenMatch m = match_images({{&far, true}, {&near, true}, {&render, true}}, render, t);
  EXPECT_EQ(m.verdict, Verdict::pass);
  EXPECT_EQ(m.chosen, 2);
  // No pass: the closest fail is reported, whichever order.
  m = match_images({{&far, true}, {&near, true}}, render, t);
  EXPECT_EQ(m.verdict, Verdict::fail);
  EXPECT_EQ(m.chosen, 1);
  EXPECT_EQ(m.comparison.metrics.failing_pixels, 5);
  m = match_images({{&near, true}, {&far, true}}, render, t);
  EXPECT_EQ(m.chosen, 0);
  // A golden of another size is an error, and any fail is closer than that
  // (grade's copy of this rule used to keep the error).
  m = match_images({{&other_size, true}, {&far, true}}, render, t);
  EXPECT_EQ(m.verdict, Verdict::fail);
  EXPECT_EQ(m.chosen, 1);
  m = match_images({{&other_size, true}}, render, t);
  EXPECT_EQ(m.verdict, Verdict::error);
  // A render with NaN is non-finite against every golden: reported at once.
  Image nan = render;
  nan.at(3, 3, 0) = std::nanf("");
  m = match_images({{&far, true}, {&render, true}}, nan, t);
  EXPECT_EQ(m.verdict, Verdict::nonfinite);
  EXPECT_EQ(m.chosen, 0);
}

class MatchGoldensTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sc_match_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    spec.file = (dir / "c.yaml").string();
    spec.golden = (dir / "main.png").string();
    spec.golden_pos = {7, 9};
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  CaseSpec spec;
};

TEST_F(MatchGoldensTest, AMissingGoldenIsAnErrorAtItsKeyAndAnAlternateCanPass) {
  Image render = ramp(16, 16, 1.0f);
  GoldenStore store;
  GoldenMatch m = match_goldens(spec, golden_candidates(spec, "llvmpipe"), render, store);
  EXPECT_EQ(m.verdict, Verdict::error);
  ASSERT_TRUE(m.has_problem);
  EXPECT_EQ(m.problem.line, 7);
  EXPECT_EQ(m.problem.column, 9);
  EXPECT_EQ(m.problem.rule, "case-missing-file");

  std::string why;
  ASSERT_TRUE(write_image(spec.golden, with_bad_pixels(render, 100), why)) << why;
  spec.alternates = {{(dir / "alt.png").string(), "", {8, 3}}};
  ASSERT_TRUE(write_image(spec.alternates[0].path, render, why)) << why;
  m = match_goldens(spec, golden_candidates(spec, "llvmpipe"), render, store);
  EXPECT_EQ(m.verdict, Verdict::pass) << m.message;
  EXPECT_EQ(m.chosen, 1);
  EXPECT_NE(m.message.find("alt.png"), std::string::npos) << "several goldens: the message names the one used";
}

TEST_F(MatchGoldensTest, AReplacedGoldenFileIsReadAgain) {
  Image render = ramp(16, 16, 1.0f);
  std::string why;
  ASSERT_TRUE(write_image(spec.golden, with_bad_pixels(render, 100), why));
  GoldenStore store;
  EXPECT_EQ(match_goldens(spec, golden_candidates(spec, ""), render, store).verdict, Verdict::fail);
  ::usleep(20000);
  ASSERT_TRUE(write_image(spec.golden, render, why));
  EXPECT_EQ(match_goldens(spec, golden_candidates(spec, ""), render, store).verdict, Verdict::pass);
}

TEST(OutputStems, UniqueEvenWhenNamesAndFoldersCollide) {
  auto spec = [](const std::string& file, const std::string& name) {
    CaseSpec s;
    s.file = file;
    s.name = name;
    return s;
  };
  auto stems = output_stems({spec("cases/a/x.yaml", "x"), spec("cases/b/x.yaml", "x"), spec("cases/c/y.yaml", "y"),
                             spec("cases/c/z.yaml", "../../etc/passwd"), spec("cases/c/z2.yaml", "y")});
  EXPECT_EQ(stems[0], "cases_a__x");
  EXPECT_EQ(stems[1], "cases_b__x");
  EXPECT_EQ(stems[2], "cases_c__y");
  EXPECT_EQ(stems[4], "cases_c__y-2");
  EXPECT_EQ(stems[3].find('/'), std::string::npos);
  EXPECT_NE(stems[3].front(), '.');
}

}  // namespace
}  // namespace sc
