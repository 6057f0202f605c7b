#include "run/case_runner.h"

#include <cmath>
#include <cstdio>

#include <chrono>
#include <filesystem>

#include "core/elapsed.h"
#include "core/rule_ids.h"
#include "core/text_util.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "run/case_images.h"
#include "run/draw_case.h"

namespace fs = std::filesystem;

namespace sc {
void apply_expectation(const CaseSpec& spec, const std::string& fingerprint, CaseResult& r) {
  const Expectation& e = spec.expect;
  if (!e.fail || (!e.on.empty() && fingerprint.find(e.on) == std::string::npos)) return;
  const std::string why = e.reason.empty() ? "" : " (" + e.reason + ")";
  switch (r.verdict) {
    case Verdict::pass:
      r.verdict = Verdict::xpass;
      r.message = "passed, but the case is marked `expect: fail`" + why + ": remove the mark";
      r.diagnostics.push_back(make_error(spec.file, e.pos.line, e.pos.column, rule_id::kCaseXpass,
                                         "the case passes: this `expect: fail` mark is stale"));
      break;
    case Verdict::fail:
    case Verdict::nonfinite:
    case Verdict::compile_error:
    case Verdict::link_error:
      r.message = "expected failure" + why + ": " + std::string(verdict_name(r.verdict)) + ": " + r.message;
      r.verdict = Verdict::xfail;
      break;
    default:
      break;
  }
}

bool check_requirements(const CaseSpec& spec, const RendererFacts& facts, CaseResult& r) {
  for (const Requirement& req : spec.required) {
    std::string why;
    if (requirement_met(req.text, facts, why)) continue;
    r.verdict = Verdict::unsupported;
    r.message = why;
    r.diagnostics.push_back(
        Diagnostic{spec.file, req.pos.line, req.pos.column, Severity::note, rule_id::kCaseUnsupported, why});
    return false;
  }
  return true;
}

CaseResult CaseRunner::run(const CaseSpec& spec, const std::string& out_stem, const MainSources& sources) {
  CaseResult r;
  r.name = spec.name;
  r.file = spec.file;
  r.renderer = renderer_.describe();
  const RendererFacts facts = renderer_.facts();
  r.backend = facts.backend;
  if (!check_requirements(spec, facts, r)) return r;

  Image image;
  if (draw_case(renderer_, spec, sources, image, r)) {
    const std::string stem = out_stem.empty() ? safe_file_stem(spec.name) : out_stem;
    switch (options_.mode) {
      case RunMode::check: check(spec, image, stem, r); break;
      case RunMode::bless: bless(spec, image, stem, r); break;
      case RunMode::render: {
        auto t0 = Clock::now();
        std::string why;
        if (write_image(options_.render_output, image, why)) {
          r.verdict = Verdict::pass;
          r.message = "wrote " + options_.render_output;
          r.written.push_back(options_.render_output);
        } else {
          r.verdict = Verdict::error;
          r.message = why;
        }
        r.phases.write = ms_since(t0);
        return r;
      }
    }
  }
  if (options_.mode == RunMode::check) apply_expectation(spec, r.renderer, r);
  return r;
}

void CaseRunner::check(const CaseSpec& spec, const Image& render, const std::string& out_stem, CaseResult& r) {
  if (spec.golden.empty()) {
    r.verdict = Verdict::error;
    r.message = "the case names no golden image";
    r.diagnostics.push_back(make_error(spec.file, 1, 1, rule_id::kCaseMissingKey,
                                       "missing required key 'golden' (run `shadercheck bless` to create one)"));
    return;
  }
  const std::vector<GoldenCandidate> candidates = golden_candidates(spec, renderer_.describe());
  GoldenMatch m = match_goldens(spec, candidates, render, goldens_);
  r.phases.golden += m.golden_ms;
  r.phases.compare += m.compare_ms;
  r.verdict = m.verdict;
  r.message = m.message;
  if (m.has_problem) {
    r.diagnostics.push_back(m.problem);
    write_report_images(spec, render, m, true, out_stem, false, r);
    return;
  }
  r.metrics = match_metrics(m, render, spec.tolerance);
  const CasePhases& p = r.phases;
  if (options_.explain && options_.case_timeout_s > 0 &&
      p.load + p.build + p.draw + p.readback + p.golden + p.compare > options_.case_timeout_s * 1000) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "the case did not finish within the %.1f s time limit (--timeout)",
                  options_.case_timeout_s);
    r.verdict = Verdict::timeout;
    r.message = buf;
    return;
  }
  if (r.verdict == Verdict::fail && options_.explain && m.golden && m.chosen >= 0)
    options_.explain(renderer_, spec, render, ExpectedImage{m.golden, candidates[m.chosen].is8}, r);
  write_outputs(render, m, m.chosen >= 0 ? &candidates[m.chosen] : nullptr, out_stem, r);
  write_report_images(spec, render, m, m.chosen >= 0 ? candidates[m.chosen].is8 : true, out_stem,
                      r.verdict == Verdict::pass, r);
}

void CaseRunner::write_report_images(const CaseSpec& spec, const Image& render, const GoldenMatch& m, bool golden_is8,
                                     const std::string& out_stem, bool passed, CaseResult& r) {
  if (options_.report_dir.empty()) return;
  auto t0 = Clock::now();
  const fs::path dir = fs::path(options_.report_dir) / "images";
  std::error_code ec;
  fs::create_directories(dir, ec);
  // Drawn against the golden as the comparator saw it (quantised for a PNG golden,
  // floats for EXR); the page's PNGs quantise what they show.
  const Image shown = shown_render(render, golden_is8);
  // The report links its images relative to its folder; they are not outputs a user asked for by name.
  auto put = [&](const std::string& suffix, const Image& img, std::string& field) {
    const std::string name = out_stem + suffix + ".png";
    if (write_case_image((dir / name).string(), img, r, false)) field = "images/" + name;
  };
  put("", shown, r.images.render);
  if (!passed && m.golden) {
    const Image& golden = *m.golden;
    put(".golden", golden, r.images.golden);
    if (same_shape(shown, golden)) {
      put(".diff", shown_difference(shown, golden), r.images.diff);
      put(".mask", shown_mask(shown, golden, spec.tolerance), r.images.mask);
    }
  }
  r.phases.write += ms_since(t0);
}

void CaseRunner::write_outputs(const Image& render, const GoldenMatch& m, const GoldenCandidate* golden,
                               const std::string& out_stem, CaseResult& r) {
  if (options_.out_dir.empty() || !golden) return;
  auto t0 = Clock::now();
  std::error_code ec;
  fs::create_directories(options_.out_dir, ec);
  const std::string base = (fs::path(options_.out_dir) / out_stem).string();
  const std::string ext = golden->is8 ? ".png" : ".exr";
  // The render in the golden's own format, so it can be inspected or promoted by hand.
  write_case_image(base + ext, render, r);
  if (r.verdict != Verdict::pass) {
    // The golden beside it, so the folder stands alone (reports link to both).
    std::string copy = base + ".golden" + ext;
    fs::copy_file(golden->path, copy, fs::copy_options::overwrite_existing, ec);
    if (!ec) r.written.push_back(copy);
    else r.diagnostics.push_back(make_warning(copy, 0, 0, rule_id::kOutput, "cannot write: " + ec.message()));
    const Image shown = shown_render(render, golden->is8);
    if (m.golden && same_shape(shown, *m.golden)) write_case_image(base + ".diff.png", shown_difference(shown, *m.golden), r);
  }
  r.phases.write = ms_since(t0);
}

void CaseRunner::bless(const CaseSpec& spec, const Image& render, const std::string& out_stem, CaseResult& r) {
  if (spec.golden.empty()) {
    r.verdict = Verdict::error;
    r.message = "the case names no golden file to write (add `golden: ../golden/NAME.png`)";
    return;
  }
  // Never bless what could not pass: NaN/Inf, or a blank image.
  for (float v : render.pixels)
    if (!std::isfinite(v)) {
      r.verdict = Verdict::nonfinite;
      r.message = "not blessed: the render has NaN or Inf pixels";
      return;
    }
  const std::vector<GoldenCandidate> candidates = golden_candidates(spec, renderer_.describe());
  if (is_constant(candidates.front().is8 ? quantize_8bit(render) : render)) {
    r.verdict = Verdict::fail;
    r.message = "not blessed: the render is blank (a constant image cannot be a golden)";
    return;
  }
  std::error_code ec;
  std::vector<GoldenCandidate> present;
  for (const GoldenCandidate& g : candidates)
    if (fs::exists(g.path, ec)) present.push_back(g);
  GoldenMatch m = match_goldens(spec, present, render, goldens_);
  // --html: the new render, and what it replaces (before the golden is overwritten).
  write_report_images(spec, render, m, m.chosen >= 0 ? present[m.chosen].is8 : candidates.front().is8, out_stem,
                      present.empty() || m.verdict == Verdict::pass, r);
  if (!present.empty() && m.verdict == Verdict::pass) {
    r.verdict = Verdict::pass;
    r.message = m.comparison.exact ? "golden unchanged (identical)"
                                   : "golden unchanged (within tolerance: " + m.message + ")";
    return;
  }
  // A golden keyed to this renderer takes the new render; otherwise the main one.
  const std::string target = candidates.front().path;
  auto t0 = Clock::now();
  fs::create_directories(fs::path(target).parent_path(), ec);
  std::string why;
  if (!write_image(target, render, why)) {
    r.verdict = Verdict::error;
    r.message = why;
    return;
  }
  r.phases.write = ms_since(t0);
  r.verdict = Verdict::pass;
  r.message = "wrote " + target;
  r.written.push_back(target);
  goldens_.forget(target);
}

}  // namespace sc
