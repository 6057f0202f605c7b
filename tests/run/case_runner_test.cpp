// The case runner against a recording fake renderer: verdicts for each way a case
// can go wrong, the uniform reset, and what each mode writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "image/image_io.h"
#include "run/case_runner.h"

namespace fs = std::filesystem;

namespace sc {
namespace {

// A runner's options by mode and its two paths (the other members at their defaults).
RunOptions options(RunMode mode, const std::string& out_dir, const std::string& render_output) {
  RunOptions o;
  o.mode = mode;
  o.out_dir = out_dir;
  o.render_output = render_output;
  return o;
}

class FakeRenderer : public Renderer {
 public:
  ProgramBuild next_build;
  bool fail_render = false;
  Image image;
  std::vector<FrameSpec> frames;
  int builds = 0;

  ProgramBuild build(const ShaderSource& vs, const ShaderSource& fs) override {
    ++builds;
    ProgramBuild b = next_build;
    b.id = 0;
    return b;
  }
  RenderOutput render(const FrameSpec& f) override {
    frames.push_back(f);
    RenderOutput o;
    if (fail_render) {
      o.error = "out of memory";
      return o;
    }
    o.ok = true;
    o.image = image;
    return o;
  }
  std::string describe() const override { return "fake"; }
  RendererFacts facts() const override {
    RendererFacts f;
    f.backend = "fake";
    f.fingerprint = "fake";
    f.gl_major = 3;
    f.gl_minor = 3;
    f.extensions = {"GL_ARB_fake"};
    return f;
  }
};

Image gradient(int w, int h, float k = 1.0f) {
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

class CaseRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sc_runner_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    std::ofstream(dir / "a.vert") << "#version 330 core\nvoid main() {}\n";
    std::ofstream(dir / "a.frag") << "#version 330 core\nvoid main() {}\n";
    spec.file = (dir / "c.yaml").string();
    spec.name = "c";
    spec.width = 16;
    spec.height = 16;
    ObjectSpec o;
    o.name = "main";
    o.shaders.vertex = (dir / "a.vert").string();
    o.shaders.fragment = (dir / "a.frag").string();
    spec.objects.push_back(o);
    spec.golden = (dir / "g.png").string();
    spec.golden_pos = {9, 9};
    fake.image = gradient(16, 16);
    fake.next_build.uniforms = {{"objectColor", glsl::type_from_name("vec3"), 1},
                                {"model", glsl::type_from_name("mat4"), 1},
                                {"strength", glsl::type_from_name("float"), 1}};
  }
  void TearDown() override { fs::remove_all(dir); }

  fs::path dir;
  CaseSpec spec;
  FakeRenderer fake;
};

TEST_F(CaseRunnerTest, PassesAgainstItsOwnBlessedGoldenAndBlessWritesOnlyWhenNeeded) {
  CaseRunner bless(fake, options(RunMode::bless, "", ""));
  CaseResult b1 = bless.run(spec);
  EXPECT_EQ(b1.verdict, Verdict::pass) << b1.message;
  ASSERT_EQ(b1.written.size(), 1u);
  EXPECT_TRUE(fs::exists(spec.golden));
  CaseResult b2 = bless.run(spec);
  EXPECT_TRUE(b2.written.empty()) << "an unchanged render must not rewrite the golden";

  CaseRunner check(fake, options(RunMode::check, "", ""));
  CaseResult r = check.run(spec);
  EXPECT_EQ(r.verdict, Verdict::pass) << r.message;
  EXPECT_TRUE(r.metrics.present);

  fake.image = gradient(16, 16, 0.5f);
  CaseResult f = check.run(spec);
  EXPECT_EQ(f.verdict, Verdict::fail) << f.message;
  CaseResult b3 = bless.run(spec);
  EXPECT_EQ(b3.written.size(), 1u) << "a render that no longer passes is re-blessed";
}

TEST_F(CaseRunnerTest, CheckNeverWritesGoldensAndMissingGoldenIsAnErrorAtItsLine) {
  CaseRunner check(fake, options(RunMode::check, "", ""));
  CaseResult r = check.run(spec);
  EXPECT_EQ(r.verdict, Verdict::error);
  EXPECT_FALSE(fs::exists(spec.golden));
  bool located = false;
  for (const auto& d : r.diagnostics)
    if (d.file == spec.file && d.line == 9 && d.column == 9) located = true;
  EXPECT_TRUE(located);
}

TEST_F(CaseRunnerTest, CompileAndLinkErrorsGetTheirVerdictsAndDiagnostics) {
  fake.next_build.status = ProgramBuild::Status::compile_error;
  fake.next_build.diagnostics = {make_error(spec.objects[0].shaders.fragment, 3, 5, "compile", "bad")};
  CaseRunner check(fake, options(RunMode::check, "", ""));
  CaseResult r = check.run(spec);
  EXPECT_EQ(r.verdict, Verdict::compile_error);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].line, 3);
  EXPECT_NE(r.message.find("(1 error)"), std::string::npos) << r.message;
  EXPECT_TRUE(fake.frames.empty()) << "nothing is drawn when the program does not build";

  fake.next_build.status = ProgramBuild::Status::link_error;
  EXPECT_EQ(check.run(spec).verdict, Verdict::link_error);
}

TEST_F(CaseRunnerTest, EveryActiveUniformIsSetEachCaseSoNothingLeaks) {
  std::string why;
  ASSERT_TRUE(write_image(spec.golden, fake.image, why)) << why;
  CaseRunner check(fake, options(RunMode::check, "", ""));
  UniformValue v;
  v.name = "strength";
  v.values = {0.75};
  v.kinds = {UniformValue::Scalar::number};
  CaseSpec first = spec;
  first.objects[0].uniforms = {v};
  check.run(first);
  check.run(spec);  // the second case does not bind `strength`
  ASSERT_EQ(fake.frames.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const auto& settings = fake.frames[k].draws.at(0).uniforms;
    ASSERT_EQ(settings.size(), 3u);
    for (const auto& s : settings)
      if (s.name == "strength") {
        EXPECT_EQ(s.values.at(0), k == 0 ? 0.75 : 0.0);
      }
  }
}

TEST_F(CaseRunnerTest, UniformThatDoesNotFitIsAnErrorVerdict) {
  UniformValue v;
  v.name = "objectColor";
  v.values = {1, 2};
  v.kinds = {UniformValue::Scalar::integer, UniformValue::Scalar::integer};
  v.outer = 2;
  v.pos = {4, 16};
  v.key_path = "uniforms.objectColor";
  spec.objects[0].uniforms = {v};
  CaseRunner check(fake, options(RunMode::check, "", ""));
  CaseResult r = check.run(spec);
  EXPECT_EQ(r.verdict, Verdict::error);
  bool located = false;
  for (const auto& d : r.diagnostics)
    if (d.rule == "uniform-type" && d.line == 4 && d.column == 16) located = true;
  EXPECT_TRUE(located);
}

TEST_F(CaseRunnerTest, RenderFailureIsAnError) {
  fake.fail_render = true;
  CaseRunner check(fake, options(RunMode::check, "", ""));
  CaseResult r = check.run(spec);
  EXPECT_EQ(r.verdict, Verdict::error);
  EXPECT_NE(r.message.find("out of memory"), std::string::npos);
}

TEST_F(CaseRunnerTest, BlessRefusesNonFiniteAndBlankRenders) {
  CaseRunner bless(fake, options(RunMode::bless, "", ""));
  fake.image.at(3, 3, 1) = std::nanf("");
  EXPECT_EQ(bless.run(spec).verdict, Verdict::nonfinite);
  fake.image = Image(16, 16, 4, 0.2f);
  EXPECT_EQ(bless.run(spec).verdict, Verdict::fail);
  EXPECT_FALSE(fs::exists(spec.golden));
}

TEST_F(CaseRunnerTest, OutDirGetsTheRenderAndADiffOnlyOnFailure) {
  std::string why;
  ASSERT_TRUE(write_image(spec.golden, fake.image, why));
  fs::path out = dir / "out";
  CaseRunner check(fake, options(RunMode::check, out.string(), ""));
  CaseResult ok = check.run(spec);
  EXPECT_TRUE(fs::exists(out / "c.png"));
  EXPECT_FALSE(fs::exists(out / "c.diff.png"));
  fake.image = gradient(16, 16, 0.4f);
  CaseResult bad = check.run(spec);
  EXPECT_EQ(bad.verdict, Verdict::fail);
  EXPECT_TRUE(fs::exists(out / "c.diff.png"));
}

TEST_F(CaseRunnerTest, OutDirCopiesTheGoldenBesideAFailureUnderTheGivenStem) {
  std::string why;
  ASSERT_TRUE(write_image(spec.golden, gradient(16, 16, 0.4f), why));
  fs::path out = dir / "out";
  CaseRunner check(fake, options(RunMode::check, out.string(), ""));
  CaseResult bad = check.run(spec, "cases_a__c");
  EXPECT_EQ(bad.verdict, Verdict::fail);
  for (const char* f : {"cases_a__c.png", "cases_a__c.golden.png", "cases_a__c.diff.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(bad.written.size(), 3u);
}

TEST_F(CaseRunnerTest, ExpectFailTurnsAFailureIntoXfailAndAPassIntoXpass) {
  std::string why;
  ASSERT_TRUE(write_image(spec.golden, fake.image, why));
  spec.expect.fail = true;
  spec.expect.reason = "llvmpipe bug 1234";
  spec.expect.pos = {4, 9};
  CaseRunner check(fake, options(RunMode::check, "", ""));
  CaseResult passed = check.run(spec);
  EXPECT_EQ(passed.verdict, Verdict::xpass);
  ASSERT_FALSE(passed.diagnostics.empty());
  EXPECT_EQ(passed.diagnostics.back().rule, "case-xpass");
  EXPECT_EQ(passed.diagnostics.back().line, 4);
  fake.image = gradient(16, 16, 0.4f);
  CaseResult failed = check.run(spec);
  EXPECT_EQ(failed.verdict, Verdict::xfail) << failed.message;
  EXPECT_NE(failed.message.find("llvmpipe bug 1234"), std::string::npos) << failed.message;
  EXPECT_FALSE(is_failure(failed.verdict));
  // A mark limited to another renderer does not apply here.
  spec.expect.on = "softpipe";
  EXPECT_EQ(check.run(spec).verdict, Verdict::fail);
}

TEST_F(CaseRunnerTest, MissingRequirementIsUnsupportedAndNothingIsDrawn) {
  std::string why;
  ASSERT_TRUE(write_image(spec.golden, fake.image, why));
  spec.required = {{"GL_ARB_fake", {3, 3}}, {"gl >= 3.3", {3, 20}}};
  CaseRunner check(fake, options(RunMode::check, "", ""));
  EXPECT_EQ(check.run(spec).verdict, Verdict::pass);
  spec.required.push_back({"GL_ARB_gpu_shader_fp64", {3, 40}});
  size_t frames = fake.frames.size();
  CaseResult r = check.run(spec);
  EXPECT_EQ(r.verdict, Verdict::unsupported);
  EXPECT_NE(r.message.find("GL_ARB_gpu_shader_fp64"), std::string::npos) << r.message;
  EXPECT_EQ(fake.frames.size(), frames) << "an unsupported case must not be drawn";
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].column, 40);
  spec.required = {{"gl >= 4.5", {1, 1}}};
  EXPECT_EQ(check.run(spec).verdict, Verdict::unsupported);
  spec.required = {{"egl", {1, 1}}};
  EXPECT_EQ(check.run(spec).verdict, Verdict::unsupported);
}

TEST_F(CaseRunnerTest, RenderModeWritesTheRequestedFile) {
  fs::path target = dir / "r.exr";
  CaseRunner render(fake, options(RunMode::render, "", target.string()));
  CaseResult r = render.run(spec);
  EXPECT_EQ(r.verdict, Verdict::pass) << r.message;
  Image back;
  std::string why;
  ASSERT_TRUE(read_image(target.string(), back, why)) << why;
  EXPECT_EQ(back.pixels, fake.image.pixels);
}

}  // namespace
}  // namespace sc
