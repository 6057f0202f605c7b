#include "run/case_runner.h"

#include <sys/stat.h>

#include <cmath>

#include <chrono>
#include <filesystem>

#include "core/text_util.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "run/draw_case.h"

namespace fs = std::filesystem;

namespace sc {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }


std::string safe_file_name(const std::string& name) {
  std::string s;
  for (char ch : name) s += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.') ? ch : '_';
  return s.empty() ? "case" : s;
}

}  // namespace

bool CaseRunner::golden(const std::string& path, Image& out, std::string& error) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    error = "golden not found: " + path;
    return false;
  }
  auto it = goldens_.find(path);
  if (it != goldens_.end() && it->second.mtime == st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec &&
      it->second.size == st.st_size) {
    out = it->second.image;
    return true;
  }
  Image img;
  if (!read_image(path, img, error)) return false;
  goldens_[path] = CachedGolden{st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec, st.st_size, img};
  out = std::move(img);
  return true;
}

CaseResult CaseRunner::run(const CaseSpec& spec) {
  CaseResult r;
  r.name = spec.name;
  r.file = spec.file;
  r.renderer = renderer_.describe();

  Image image;
  if (!draw_case(renderer_, spec, MainSources{}, image, r)) return r;

  switch (options_.mode) {
    case RunMode::check: check(spec, image, r); break;
    case RunMode::bless: bless(spec, image, r); break;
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
      break;
    }
  }
  return r;
}

std::vector<CaseRunner::Candidate> CaseRunner::candidates(const CaseSpec& spec) const {
  // Goldens for this renderer first, then the main one, then other alternates.
  std::vector<Candidate> out;
  const std::string fingerprint = renderer_.describe();
  for (const auto& a : spec.alternates)
    if (!a.renderer.empty() && fingerprint.find(a.renderer) != std::string::npos) out.push_back({a.path, a.pos});
  out.push_back({spec.golden, spec.golden_pos});
  for (const auto& a : spec.alternates)
    if (a.renderer.empty()) out.push_back({a.path, a.pos});
  return out;
}

void CaseRunner::check(const CaseSpec& spec, const Image& render, CaseResult& r) {
  if (spec.golden.empty()) {
    r.verdict = Verdict::error;
    r.message = "the case names no golden image";
    r.diagnostics.push_back(make_error(spec.file, 1, 1, "case-missing-key",
                                       "missing required key 'golden' (run `shadercheck bless` to create one)"));
    return;
  }
  const std::vector<Candidate> goldens = candidates(spec);
  bool reported = false;
  for (const Candidate& g : goldens) {
    const std::string suffix = goldens.size() > 1 ? " (golden " + g.path + ")" : "";
    auto t0 = Clock::now();
    bool is8 = image_format_of(g.path) == ImageFormat::png;
    Digest key;
    bool have_key = false;
    if (identical_to_known_golden(g.path, render, is8, key, have_key)) {
      r.phases.golden += ms_since(t0);
      r.verdict = Verdict::pass;
      r.message = "identical" + suffix;
      r.metrics = CaseMetrics{};
      r.metrics.present = true;
      r.metrics.psnr = -1;  // infinite
      write_outputs(spec, render, nullptr, g.path, r);
      return;
    }
    Image gold;
    std::string why;
    bool have = golden(g.path, gold, why);
    r.phases.golden += ms_since(t0);
    if (!have) {
      r.verdict = Verdict::error;
      r.message = why;
      r.diagnostics.push_back(make_error(spec.file, g.pos.line, g.pos.column, "case-missing-file",
                                         "golden: " + why + " (create it with `shadercheck bless`)"));
      return;
    }
    auto t1 = Clock::now();
    Comparison c = compare_images(render, gold, spec.tolerance, is8);
    r.phases.compare += ms_since(t1);
    if (have_key)
      digests_.store(key, GoldenFacts{pixel_digest(gold, is8), gold.width, gold.height, gold.channels,
                                      is_constant(gold)});
    // Report the first golden that passes, else the closest one (fewest failing pixels).
    bool better = !reported || c.outcome == CompareOutcome::pass ||
                  (c.outcome == CompareOutcome::fail && r.verdict == Verdict::fail &&
                   c.metrics.failing_pixels < r.metrics.failing_pixels);
    if (better) {
      reported = true;
      r.metrics = metrics_of(c);
      r.message = c.message + suffix;
      switch (c.outcome) {
        case CompareOutcome::pass: r.verdict = Verdict::pass; break;
        case CompareOutcome::fail: r.verdict = Verdict::fail; break;
        case CompareOutcome::nonfinite: r.verdict = Verdict::nonfinite; break;
        case CompareOutcome::error: r.verdict = Verdict::error; break;
      }
      write_outputs(spec, render, r.verdict == Verdict::pass ? nullptr : &c, g.path, r);
    }
    if (r.verdict == Verdict::pass || r.verdict == Verdict::nonfinite) return;
  }
}

void CaseRunner::write_outputs(const CaseSpec& spec, const Image& render, const Comparison* failed,
                               const std::string& golden_path, CaseResult& r) {
  if (options_.out_dir.empty()) return;
  r.written.clear();  // a later, closer golden replaces what an earlier one wrote
  const bool is8 = image_format_of(golden_path) == ImageFormat::png;
  auto t0 = Clock::now();
  std::error_code ec;
  fs::create_directories(options_.out_dir, ec);
  std::string base = (fs::path(options_.out_dir) / safe_file_name(spec.name)).string();
  std::string why;
  // The render in the golden's own format, so it can be inspected or promoted by hand.
  std::string render_path = base + (is8 ? ".png" : ".exr");
  if (write_image(render_path, render, why)) r.written.push_back(render_path);
  if (failed && failed->compared.width > 0) {
    auto it = goldens_.find(golden_path);
    if (it != goldens_.end() && it->second.image.width == failed->compared.width &&
        it->second.image.height == failed->compared.height &&
        it->second.image.channels == failed->compared.channels) {
      std::string diff_path = base + ".diff.png";
      if (write_image(diff_path, amplified_difference(failed->compared, it->second.image, 8.0f), why))
        r.written.push_back(diff_path);
    }
  }
  r.phases.write = ms_since(t0);
}

bool CaseRunner::identical_to_known_golden(const std::string& golden_path, const Image& render, bool is8,
                                           Digest& key, bool& have_key) {
  have_key = digests_.file_key(golden_path, key);
  GoldenFacts facts;
  if (!have_key || !digests_.lookup(key, golden_path, facts)) return false;
  if (facts.constant || facts.width != render.width || facts.height != render.height ||
      facts.channels != render.channels)
    return false;
  // NaN quantises to 0 in a PNG: a non-finite render must take the full path.
  bool finite = false;
  Digest d = pixel_digest(render, is8, &finite);
  return finite && d == facts.pixels;
}

void CaseRunner::bless(const CaseSpec& spec, const Image& render, CaseResult& r) {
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
  const std::vector<Candidate> goldens = candidates(spec);
  bool is8 = image_format_of(goldens.front().path) == ImageFormat::png;
  if (is_constant(is8 ? quantize_8bit(render) : render)) {
    r.verdict = Verdict::fail;
    r.message = "not blessed: the render is blank (a constant image cannot be a golden)";
    return;
  }
  std::string why;
  std::error_code ec;
  for (const Candidate& g : goldens) {
    Image gold;
    if (!fs::exists(g.path, ec) || !golden(g.path, gold, why)) continue;
    Comparison c = compare_images(render, gold, spec.tolerance, image_format_of(g.path) == ImageFormat::png);
    if (c.outcome == CompareOutcome::pass) {
      r.verdict = Verdict::pass;
      r.message = c.exact ? "golden unchanged (identical)" : "golden unchanged (within tolerance: " + c.message + ")";
      return;
    }
  }
  // A golden keyed to this renderer takes the new render; otherwise the main one.
  const std::string target = goldens.front().path;
  auto t0 = Clock::now();
  fs::create_directories(fs::path(target).parent_path(), ec);
  if (!write_image(target, render, why)) {
    r.verdict = Verdict::error;
    r.message = why;
    return;
  }
  r.phases.write = ms_since(t0);
  r.verdict = Verdict::pass;
  r.message = "wrote " + target;
  r.written.push_back(target);
  goldens_.erase(target);
}

}  // namespace sc
