#include "grade/scoring.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/rule_ids.h"
#include "grade/grade_job.h"

namespace sc::grade {
namespace {

bool has_rule(const CaseResult& r, const char* rule) {
  for (const Diagnostic& d : r.diagnostics)
    if (d.rule == rule) return true;
  return false;
}

std::string percent(double f) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f%%", 100.0 * f);
  return buf;
}

}  // namespace

double partial_credit(const Scoring& s, double failing_share) {
  if (!(failing_share >= 0)) return 0;  // NaN
  if (failing_share <= s.full_at) return 1;
  if (failing_share >= s.zero_at) return 0;
  return (s.zero_at - failing_share) / (s.zero_at - s.full_at);
}

const std::vector<std::string>& failure_categories() {
  static const std::vector<std::string> c = {"compile_error", "link_error", "timeout", "crash", "nonfinite",
                                             "blank", "flat", "darker", "brighter", "colour", "shape", "interface",
                                             "memory", "missing_file", "fail", "error"};
  return c;
}


namespace {
CaseScore score_without_hint(const GradedCase& gc, const CaseResult& r, double timeout_s);
}

std::string measured_cause(const CaseResult& r) {
  for (const Diagnostic& d : r.diagnostics)
    if (!rule_id::cause_term_of(d.rule).empty()) return std::string(rule_id::cause_term_of(d.rule));
  return "";
}

CaseScore score_case(const GradedCase& gc, const CaseResult& r, double timeout_s) {
  CaseScore s = score_without_hint(gc, r, timeout_s);
  if (s.passed) return s;
  // A measured cause beats a guess from brighter/darker: the instructor's hint for
  // that term if there is one, and never a category hint that may blame another term.
  const std::string term = measured_cause(r);
  s.cause = term;
  auto hint = gc.hints.find(term.empty() ? s.category : term);
  if (hint != gc.hints.end()) s.reason += ". Likely: " + hint->second;
  return s;
}

namespace {

CaseScore score_without_hint(const GradedCase& gc, const CaseResult& r, double timeout_s) {
  CaseScore s;
  s.max_points = gc.points;
  const long pixels = static_cast<long>(gc.spec.width) * gc.spec.height;
  switch (r.verdict) {
    case Verdict::pass:
      s.points = gc.points;
      s.passed = true;
      s.category = "pass";
      s.reason = r.metrics.present && r.metrics.failing_pixels == 0 && r.metrics.differing_pixels == 0
                     ? "matches the expected image"
                     : "matches the expected image within the tolerance";
      return s;
    case Verdict::fail: {
      if (has_rule(r, rule_id::kGradeConstantRender)) {
        s.category = "blank";
        s.reason = "your render is one flat colour: a blank or constant image earns nothing";
        return s;
      }
      if (has_rule(r, rule_id::kGradeFlatObject)) {
        s.category = "flat";
        s.reason = "the cube is one flat colour where the expected image is shaded: no lighting reaches your "
                   "image, so it earns nothing however few pixels differ";
        return s;
      }
      if (has_rule(r, rule_id::kGradeInterface)) {
        s.category = "interface";
        s.reason = r.message;
        return s;
      }
      s.category = "fail";
      for (const char* k : {rule_id::kGradeDarker, rule_id::kGradeBrighter, rule_id::kGradeColour, rule_id::kGradeShape})
        if (has_rule(r, k)) s.category = std::string(k).substr(rule_id::kGradePrefix.size());  // "grade-darker" -> "darker"
      double share = pixels > 0 ? static_cast<double>(r.metrics.failing_pixels) / pixels : 1.0;
      std::string what = std::to_string(r.metrics.failing_pixels) + " pixels (" + percent(share) +
                         ") differ from the expected image beyond the tolerance (" +
                         std::to_string(r.metrics.allowed_failing) + " allowed)";
      if (gc.scoring.mode == Scoring::Mode::partial) {
        double f = partial_credit(gc.scoring, share);
        s.points = gc.points * f;
        s.reason = what + ": " + percent(f) + " of the points (full credit up to " + percent(gc.scoring.full_at) +
                   " differing pixels, none from " + percent(gc.scoring.zero_at) + ")";
      } else {
        s.reason = what;
      }
      return s;
    }
    case Verdict::nonfinite:
      s.category = "nonfinite";
      s.reason = std::to_string(r.metrics.nonfinite_pixels) +
                 " pixels are NaN or Inf (shown magenta): often pow() of a negative base, or a division by zero; "
                 "such an image earns nothing";
      return s;
    case Verdict::compile_error:
      s.category = "compile_error";
      s.reason = r.message + ": see the compiler messages above";
      return s;
    case Verdict::link_error:
      s.category = "link_error";
      s.reason = r.message + ": the vertex shader's outputs and the fragment shader's inputs must match";
      return s;
    case Verdict::timeout: {
      char buf[160];
      std::snprintf(buf, sizeof(buf),
                    "the shader did not finish within the %.1f s time limit: look for a loop that runs too long",
                    timeout_s);
      s.category = "timeout";
      s.reason = buf;
      return s;
    }
    case Verdict::crash:
      s.category = "crash";
      s.reason = "the renderer crashed on this shader (" + r.message +
                 "): most often it needed more memory than the grader allows (very large arrays or loops)";
      return s;
    case Verdict::error:
      if (has_rule(r, rule_id::kGradeMemory)) {
        s.category = "memory";
        s.reason = "compiling or running your shader needed more memory than the grader allows: look for very "
                   "large arrays or loops";
        return s;
      }
      s.category = has_rule(r, rule_id::kGradeMissingFile) || has_rule(r, rule_id::kGradeUnreadableFile) ||
                           has_rule(r, rule_id::kGradeNotText) || has_rule(r, rule_id::kGradeEmptyFile) ||
                           has_rule(r, rule_id::kGradeAmbiguousFile) || has_rule(r, rule_id::kGradeBadArchive)
                       ? "missing_file"
                       : "error";
      s.reason = r.message;
      return s;
    case Verdict::xfail:
    case Verdict::xpass:
    case Verdict::unsupported:
    case Verdict::interrupted:
      // Not what a graded case ends with (grade sets no `expect:` and finishes or resumes
      // every case), but should one come back it is named and earns nothing.
      s.category = verdict_name(r.verdict);
      s.reason = r.message.empty() ? verdict_info(r.verdict).meaning : r.message;
      return s;
  }
  return s;
}

}  // namespace

}  // namespace sc::grade
