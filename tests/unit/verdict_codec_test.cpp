// The verdict table (core/verdict.h), the exit status it gives a run, and the
// worker -> parent codec (run/result_codec.h): round trips, and no crash or
// false success on a cut or corrupted message.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "run/case_result.h"
#include "run/result_codec.h"

namespace sc {
namespace {

TEST(Verdicts, EveryNameParsesBackAndLabelsAreUnique) {
  std::set<std::string> labels;
  for (const VerdictInfo& v : kVerdicts) {
    Verdict back = Verdict::pass;
    ASSERT_TRUE(parse_verdict(v.name, back)) << v.name;
    EXPECT_EQ(back, v.verdict);
    EXPECT_TRUE(labels.insert(v.label).second) << v.label;
  }
  Verdict x;
  EXPECT_FALSE(parse_verdict("passed", x));
}

TEST(Verdicts, ExitStatusIsTheWorstClassInTheRun) {
  auto with = [](std::initializer_list<Verdict> vs) {
    std::vector<CaseResult> rs;
    for (Verdict v : vs) {
      CaseResult r;
      r.verdict = v;
      rs.push_back(r);
    }
    return exit_status_of(rs);
  };
  EXPECT_EQ(with({Verdict::pass, Verdict::xfail, Verdict::unsupported}), ExitStatus::ok);
  EXPECT_EQ(with({Verdict::pass, Verdict::xpass}), ExitStatus::failed);
  EXPECT_EQ(with({Verdict::timeout, Verdict::pass}), ExitStatus::failed);
  EXPECT_EQ(with({Verdict::fail, Verdict::error}), ExitStatus::usage);
  EXPECT_EQ(with({Verdict::error, Verdict::interrupted}), ExitStatus::interrupted);
  EXPECT_EQ(with({}), ExitStatus::usage) << "no cases at all is a usage error";
  Summary s = summarize({CaseResult{}, CaseResult{}}, 1);
  EXPECT_EQ(s.failures, 2);  // default verdict is error
  EXPECT_FALSE(s.interrupted);
}

CaseResult sample() {
  CaseResult r;
  r.name = "spec\xc3\xa9";
  r.file = "cases/a.yaml";
  r.verdict = Verdict::link_error;
  r.message = std::string("with a NUL \0 inside", 19);
  r.diagnostics.push_back(make_error("a.frag", 3, 7, "link", "`fragPos' has no matching output"));
  r.diagnostics.push_back(Diagnostic{"", 0, 0, Severity::note, "n", "note"});
  r.metrics.present = true;
  r.metrics.max_error = 0.25;
  r.metrics.max_x = 4;
  r.metrics.failing_pixels = 1234;
  r.metrics.psnr = -1;
  r.phases.draw = 0.5;
  r.time_ms = 12.5;
  r.written = {"out/a.png", "out/a.diff.png"};
  r.renderer = "llvmpipe; 4.5";
  r.images = {"images/a.png", "images/a.golden.png", "images/a.diff.png", "images/a.mask.png"};
  r.backend = "osmesa";
  return r;
}

TEST(ResultCodec, RoundTripsEveryField) {
  CaseResult r = sample(), back;
  std::string why;
  ASSERT_TRUE(decode_result(encode_result(r), back, why)) << why;
  EXPECT_EQ(back.name, r.name);
  EXPECT_EQ(back.message, r.message);
  EXPECT_EQ(back.verdict, r.verdict);
  ASSERT_EQ(back.diagnostics.size(), 2u);
  EXPECT_EQ(format(back.diagnostics[0]), format(r.diagnostics[0]));
  EXPECT_EQ(back.diagnostics[1].severity, Severity::note);
  EXPECT_TRUE(back.metrics.present);
  EXPECT_EQ(back.metrics.failing_pixels, 1234);
  EXPECT_EQ(back.metrics.psnr, -1);
  EXPECT_EQ(back.phases.draw, 0.5);
  EXPECT_EQ(back.written, r.written);
  EXPECT_EQ(back.renderer, r.renderer);
  EXPECT_EQ(back.images.render, r.images.render);
  EXPECT_EQ(back.images.golden, r.images.golden);
  EXPECT_EQ(back.images.diff, r.images.diff);
  EXPECT_EQ(back.images.mask, r.images.mask);
  EXPECT_EQ(back.backend, r.backend);
}

TEST(ResultCodec, CutOrCorruptMessagesAreRejectedNotTrusted) {
  const std::string bytes = encode_result(sample());
  CaseResult out;
  std::string why;
  for (size_t n = 0; n < bytes.size(); ++n)
    EXPECT_FALSE(decode_result(bytes.substr(0, n), out, why)) << "a prefix of " << n << " bytes decoded";
  EXPECT_FALSE(decode_result(bytes + "x", out, why)) << "trailing bytes";
  std::mt19937 rng(7);
  for (int k = 0; k < 2000; ++k) {
    std::string b = bytes;
    for (int flips = 0; flips < 3; ++flips) b[rng() % b.size()] = static_cast<char>(rng());
    CaseResult r;
    if (decode_result(b, r, why)) {
      EXPECT_LT(static_cast<size_t>(r.verdict), kVerdictCount);  // decoded: still a valid value
      // Canonical: what decodes encodes back to the same bytes (found by
      // fuzz_result_codec when metrics were copied with their padding).
      EXPECT_EQ(encode_result(r), b);
    }
  }
}

}  // namespace
}  // namespace sc
