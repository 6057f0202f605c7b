// What users see outside the console report: the failing-pixel mask, the HTML
// page's structure, GitHub annotations, coloured diagnostics and the progress bar.
// (The page in a real browser: tests/browser/html_report.sh.)
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "compare_util.h"
#include "core/diagnostic.h"
#include "core/github.h"
#include "core/progress.h"
#include "core/terminal.h"
#include "report/github.h"
#include "report/html.h"

using namespace sc;
using namespace sc_test;

namespace {

TEST(FailingMask, CountsExactlyTheComparatorsFailingPixels) {
  Image golden = gradient(48, 40);
  Image render = golden;
  // A 5x4 block far off: failing pixels.
  for (int y = 10; y < 14; ++y)
    for (int x = 20; x < 25; ++x)
      for (int c = 0; c < 3; ++c) render.at(x, y, c) = golden.at(x, y, c) < 0.5f ? 1.0f : 0.0f;
  Tolerance tol;
  tol.radius = 1;
  Comparison c = cmp(render, golden, false, tol);
  ASSERT_EQ(c.outcome, CompareOutcome::fail) << describe(c);
  std::vector<PixelState> states = pixel_states(c.compared, golden, tol);
  ASSERT_EQ(states.size(), 48u * 40u);
  long failing = 0, forgiven = 0;
  for (PixelState s : states) {
    failing += s == PixelState::failing;
    forgiven += s == PixelState::forgiven;
  }
  EXPECT_EQ(failing, c.metrics.failing_pixels);
  EXPECT_EQ(failing + forgiven, c.metrics.differing_pixels);
  // The picture: failing pixels pure red, nothing else is.
  Image mask = mask_image(states, golden);
  ASSERT_EQ(mask.width, 48);
  long red = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      red += mask.at(x, y, 0) == 1.0f && mask.at(x, y, 1) == 0.0f && mask.at(x, y, 2) == 0.0f;
  EXPECT_EQ(red, failing);
  EXPECT_EQ(mask.at(22, 12, 0), 1.0f);
  EXPECT_EQ(mask.at(0, 0, 1), mask.at(0, 0, 0));  // untouched pixels are grey
  // Other sizes cannot be compared: no states.
  EXPECT_TRUE(pixel_states(gradient(8, 8), golden, tol).empty());
}

CaseResult result(const std::string& name, Verdict v) {
  CaseResult r;
  r.name = name;
  r.file = "cases/lab/" + name + ".yaml";
  r.verdict = v;
  r.renderer = "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6";
  r.shaders = {"shaders/a.vert", "shaders/a.frag"};
  r.images.render = "images/" + name + ".png";
  if (v != Verdict::pass) {
    r.images.golden = "images/" + name + ".golden.png";
    r.images.diff = "images/" + name + ".diff.png";
    r.images.mask = "images/" + name + ".mask.png";
    r.message = "120 pixels differ (allowed 4); max error 0.5 at x=3, y=4, channel G";
    r.metrics.present = true;
    r.metrics.max_error = 0.5;
    r.metrics.max_x = 3;
    r.metrics.max_y = 4;
    r.metrics.max_channel = 1;
    r.metrics.failing_pixels = 120;
    r.metrics.allowed_failing = 4;
    r.metrics.psnr = 21.5;
    r.diagnostics.push_back(make_warning("shaders/a.frag", 7, 3, "pow-unclamped-base", "pow <of> x & y"));
  }
  return r;
}

TEST(HtmlReport, FailuresFirstWithFourImagesMetricsAndBlessCommand) {
  std::vector<CaseResult> rs = {result("alpha", Verdict::pass), result("beta", Verdict::fail),
                                result("gamma's", Verdict::fail)};
  Summary s = summarize(rs, 1234);
  HtmlContext ctx;
  ctx.bless_options = "--fragment " + shell_quote("my shader.frag");
  std::string page = run_report_html(rs, s, ctx);
  size_t beta = page.find("data-name=\"beta\""), alpha = page.find("data-name=\"alpha\"");
  ASSERT_NE(beta, std::string::npos);
  ASSERT_NE(alpha, std::string::npos);
  EXPECT_LT(beta, alpha) << "a failing case comes before the passing ones";
  for (const char* img : {"images/beta.golden.png", "images/beta.png", "images/beta.diff.png", "images/beta.mask.png"})
    EXPECT_NE(page.find(img), std::string::npos) << img;
  EXPECT_NE(page.find("data-render=\"images/beta.png\""), std::string::npos);
  EXPECT_NE(page.find("(3, 4), channel G"), std::string::npos);
  EXPECT_NE(page.find("21.50 dB"), std::string::npos);
  EXPECT_NE(page.find("shadercheck bless --fragment &apos;my shader.frag&apos; cases/lab/beta.yaml"), std::string::npos)
      << page.substr(beta, 3000);
  // A quote in a file name is quoted for the shell, then escaped for HTML.
  EXPECT_NE(page.find("&apos;cases/lab/gamma&apos;\\&apos;&apos;s.yaml&apos;"), std::string::npos);
  EXPECT_NE(page.find("pow &lt;of&gt; x &amp; y"), std::string::npos) << "diagnostics are escaped";
  EXPECT_NE(page.find("llvmpipe (LLVM 15.0.6"), std::string::npos);
  EXPECT_NE(page.find("1 passed, 2 failed (3 cases in 1.23 s)"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos) << "nothing is loaded from elsewhere";
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST(HtmlReport, ShellQuote) {
  EXPECT_EQ(shell_quote("cases/a-b_c.yaml"), "cases/a-b_c.yaml");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("$(rm)"), "'$(rm)'");
}

TEST(GithubAnnotations, EscapedAndPlacedOnTheShaderAndTheCaseFile) {
  CaseResult r;
  r.name = "x";
  r.file = "cases/x.yaml";
  r.verdict = Verdict::compile_error;
  r.message = "does not compile: 50% of it,\nreally";
  r.diagnostics.push_back(make_error("shaders/a,b:c.frag", 12, 5, "compile", "'foo' : undeclared\r\n"));
  r.diagnostics.push_back(make_warning("cases/x.yaml", 0, 0, "case-unbound", "lightColor"));
  std::string out = github_case_annotations(r, "/nonexistent-root");
  std::istringstream lines(out);
  std::vector<std::string> l;
  for (std::string s; std::getline(lines, s);) l.push_back(s);
  ASSERT_EQ(l.size(), 3u) << out;
  EXPECT_EQ(l[0], "::error file=shaders/a%2Cb%3Ac.frag,line=12,col=5,title=shadercheck compile::'foo' : undeclared%0D%0A");
  EXPECT_EQ(l[1], "::warning file=cases/x.yaml,title=shadercheck case-unbound::lightColor");
  EXPECT_EQ(l[2], "::error file=cases/x.yaml,line=1,title=shadercheck COMPILE_ERROR%3A x::does not compile: 50%25 of it,%0Areally");
  // Shared findings once per run.
  std::set<std::string> seen;
  r.verdict = Verdict::pass;
  EXPECT_EQ(github_case_annotations(r, "/nonexistent-root", &seen).size(), out.size() - l[2].size() - 1);
  EXPECT_EQ(github_case_annotations(r, "/nonexistent-root", &seen), "");
}

TEST(ColorDiagnostics, SameTextOnceTheSgrCodesAreRemoved) {
  Diagnostic d = make_error("a.frag", 3, 7, "compile", "boom");
  std::string plain = format(d), colored = format(d, true);
  EXPECT_EQ(plain, "a.frag:3:7: error: boom [compile]");
  EXPECT_NE(colored, plain);
  EXPECT_NE(colored.find("\x1b[1;31merror:"), std::string::npos) << colored;
  EXPECT_EQ(std::regex_replace(colored, std::regex("\x1b\\[[0-9;]*m"), ""), plain);
  std::string caret = caret_excerpt(d, "a\nb\n  x = y;\n", true);
  EXPECT_NE(caret.find("\x1b[1;32m"), std::string::npos);
  EXPECT_EQ(std::regex_replace(caret, std::regex("\x1b\\[[0-9;]*m"), ""), caret_excerpt(d, "a\nb\n  x = y;\n"));
}

TEST(ColorDiagnostics, AutoFollowsTheTerminalAndNoColor) {
  ColorMode m;
  ASSERT_TRUE(parse_color_mode("never", m));
  EXPECT_FALSE(use_color(m, 1));
  ASSERT_TRUE(parse_color_mode("always", m));
  setenv("NO_COLOR", "1", 1);
  EXPECT_TRUE(use_color(m, -1)) << "--color=always wins over NO_COLOR";
  ASSERT_TRUE(parse_color_mode("auto", m));
  EXPECT_FALSE(use_color(m, -1));
  unsetenv("NO_COLOR");
  EXPECT_FALSE(use_color(m, -1)) << "not a terminal";
  EXPECT_FALSE(parse_color_mode("sometimes", m));
}

TEST(ProgressBar, OnlyOnATerminalAndNeverQuiet) {
  EXPECT_EQ(Progress::choose(true, false), Progress::Mode::bar);
  EXPECT_EQ(Progress::choose(false, false), Progress::Mode::off);
  EXPECT_EQ(Progress::choose(false, false, Progress::Mode::lines), Progress::Mode::lines);
  EXPECT_EQ(Progress::choose(true, true), Progress::Mode::off);
  std::ostringstream off, bar, lines;
  {
    Progress p(off, Progress::Mode::off, 3);
    for (int i = 0; i < 3; ++i) p.step("x");
    p.finish();
  }
  EXPECT_EQ(off.str(), "");
  Progress b(bar, Progress::Mode::bar, 2);
  b.step("one");
  b.step("two");
  b.finish();
  EXPECT_NE(bar.str().find("\r[##############################] 2/2"), std::string::npos) << bar.str();
  Progress l(lines, Progress::Mode::lines, 2, 1);
  l.step("student / case", "fail");
  EXPECT_EQ(lines.str(), "fail: student / case (2 of 2)\n");
}

}  // namespace
