#include "grade/grade_job.h"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <thread>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/text_util.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "run/draw_case.h"
#ifdef SC_GRADE_HAVE_LINT
#include "lint/lint.h"
#endif

namespace fs = std::filesystem;

namespace sc::grade {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }


// Everything that goes back to the parent must be valid UTF-8 (the JSON writer
// throws otherwise), and compiler messages quote the student's bytes.
void clean_strings(CaseResult& r) {
  r.message = clean_utf8(r.message);
  for (Diagnostic& d : r.diagnostics) {
    d.message = clean_utf8(d.message);
    d.file = clean_utf8(d.file);
  }
}

// NaN/Inf shown as magenta, so the student sees where they are.
Image visible_nonfinite(const Image& img) {
  Image out = img;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      bool bad = false;
      for (int c = 0; c < img.channels; ++c) bad = bad || !std::isfinite(img.at(x, y, c));
      if (!bad) continue;
      for (int c = 0; c < img.channels; ++c) out.at(x, y, c) = (c == 1) ? 0.0f : 1.0f;
    }
  return out;
}

// Writes through a name unique to this process, so two workers writing the same
// shared image never interleave.
void write_once(const std::string& path, const Image& img) {
  std::error_code ec;
  if (fs::exists(path, ec)) return;
  fs::path p(path);
  std::string tmp = (p.parent_path() / (p.stem().string() + ".tmp" + std::to_string(::getpid()) + p.extension().string())).string();
  std::string why;
  if (write_image(tmp, img, why)) fs::rename(tmp, path, ec);
}

// Says where and how the student's image differs, as a note they can act on.
void describe_difference(const Image& theirs, const Image& want, const CaseSpec& spec, CaseResult& r) {
  if (theirs.width != want.width || theirs.height != want.height || theirs.channels < 3 || want.channels < 3) return;
  const double limit = spec.tolerance.threshold;
  long n = 0, shape = 0;
  double delta = 0, hue = 0;
  int x0 = theirs.width, y0 = theirs.height, x1 = -1, y1 = -1;
  auto is_clear = [&](const Image& img, int x, int y) {
    for (int c = 0; c < 3; ++c)
      if (std::fabs(img.at(x, y, c) - spec.clear[c]) > limit) return false;
    return true;
  };
  for (int y = 0; y < theirs.height; ++y)
    for (int x = 0; x < theirs.width; ++x) {
      double d[3];
      bool differs = false;
      for (int c = 0; c < 3; ++c) {
        d[c] = static_cast<double>(theirs.at(x, y, c)) - want.at(x, y, c);
        if (!std::isfinite(d[c])) d[c] = 0;
        differs = differs || std::fabs(d[c]) > limit;
      }
      if (!differs) continue;
      ++n;
      if (is_clear(theirs, x, y) != is_clear(want, x, y)) ++shape;
      double lum = 0.2126 * d[0] + 0.7152 * d[1] + 0.0722 * d[2];
      delta += lum;
      hue += std::fabs(d[0] - lum) + std::fabs(d[1] - lum) + std::fabs(d[2] - lum);
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
    }
  if (n == 0) return;
  delta /= static_cast<double>(n);
  char where[96];
  std::snprintf(where, sizeof(where), "in x %d..%d, y %d..%d (%ld pixels)", x0, x1, y0, y1, n);
  char amount[32];
  std::snprintf(amount, sizeof(amount), "%.3f", std::fabs(delta));
  const std::string& file = spec.file;
  if (shape * 2 > n) {
    r.diagnostics.push_back(Diagnostic{file, 0, 0, Severity::note, grade_rules::kShape,
                                       std::string("the object's outline differs from the expected image ") + where +
                                           ": check the model/view/projection order and gl_Position"});
  } else if (delta < -0.02) {
    r.diagnostics.push_back(Diagnostic{file, 0, 0, Severity::note, grade_rules::kDarker,
                                       std::string("your image is darker than expected ") + where + ", by " + amount +
                                           " on average: a light term may be missing, too weak or clamped away"});
  } else if (delta > 0.02) {
    r.diagnostics.push_back(Diagnostic{file, 0, 0, Severity::note, grade_rules::kBrighter,
                                       std::string("your image is brighter than expected ") + where + ", by " +
                                           amount + " on average: a term may be added twice, too strong or unclamped"});
  } else {
    r.diagnostics.push_back(Diagnostic{file, 0, 0, Severity::note, grade_rules::kColour,
                                       std::string("your image has the wrong colour ") + where +
                                           ": a colour or material term may be taken from the wrong uniform"});
  }
}

}  // namespace

struct GradeWorker::LintState {
#ifdef SC_GRADE_HAVE_LINT
  std::unique_ptr<lint::Linter> linter;
#endif
};

bool lint_available() {
#ifdef SC_GRADE_HAVE_LINT
  return true;
#else
  return false;
#endif
}

GradeWorker::GradeWorker(int jobs) : jobs_(jobs), lint_(std::make_unique<LintState>()) {}
GradeWorker::~GradeWorker() = default;

CaseResult GradeWorker::run(const JobSpec& job) {
  CaseResult r;
  try {
    try {
      r = job.graded ? run_case(job) : run_lint(job);
    } catch (const std::bad_alloc&) {
      // Out of address space under the memory limit: maybe this submission, maybe
      // what the worker accumulated. Once more with nothing cached decides.
      renderer_.reset();
      references_.clear();
      goldens_.clear();
      tried_ = false;
      r = job.graded ? run_case(job) : run_lint(job);
    }
  } catch (const std::bad_alloc&) {
    r = CaseResult{};
    r.name = job.graded ? job.graded->spec.name : std::string(grade_rules::kLintPrefix) + job.exercise->name;
    r.file = job.graded ? job.graded->spec.file : "";
    r.verdict = Verdict::error;
    r.message = "grading ran out of memory (the worker's --memory-limit) twice on this case";
    r.diagnostics.push_back(make_error(job.files->fragment.display, 0, 0, grade_rules::kMemory,
                                       "compiling or running the shader needs more memory than the grader allows "
                                       "(even in a fresh renderer): look for very large arrays or loops"));
  } catch (const std::exception& e) {
    r.verdict = Verdict::error;
    r.message = std::string("internal error while grading: ") + e.what();
  }
  clean_strings(r);
  return r;
}

bool GradeWorker::render_spec(const CaseSpec& spec, const StageFile* vertex, const StageFile* fragment, Image& out,
                              CaseResult& r) {
  // The student's files replace the main object's pair; they are compiled from
  // memory under the name the student gave them, so messages point at their file.
  ShaderSource vs, fs_src;
  MainSources main;
  if (vertex && vertex->submitted) {
    vs = {vertex->display, vertex->text};
    main.vertex = &vs;
  }
  if (fragment && fragment->submitted) {
    fs_src = {fragment->display, fragment->text};
    main.fragment = &fs_src;
  }
  const size_t before = r.diagnostics.size();
  if (draw_case(*renderer_, spec, main, out, r)) return true;
  // A uniform of the wrong type is the submission's fault, not the case file's.
  bool interface_error = false;
  for (size_t i = before; i < r.diagnostics.size(); ++i)
    if (r.diagnostics[i].rule == "uniform-type") {
      r.diagnostics[i].rule = grade_rules::kInterface;
      interface_error = true;
    }
  if (interface_error && r.verdict == Verdict::error) {
    r.verdict = Verdict::fail;
    r.message = "your shaders declare uniforms that do not fit the values the lab sets (see the messages)";
  }
  return false;
}

bool GradeWorker::expected(const JobSpec& job, std::vector<Expected>& out, CaseResult& r) {
  const CaseSpec& spec = job.graded->spec;
  auto t0 = Clock::now();
  if (job.reference) {
    auto it = references_.find(spec.name);
    if (it == references_.end()) {
      CaseResult ref;
      Image img;
      if (!render_spec(spec, nullptr, nullptr, img, ref)) {
        r.verdict = Verdict::error;
        r.message = "the reference shaders could not be rendered (" + ref.message + "): tell your instructor";
        return false;
      }
      it = references_.emplace(spec.name, std::move(img)).first;
    }
    out.push_back({"", it->second, false});
  } else {
    // Same order as CaseRunner::candidates: this renderer's own goldens, the main
    // one, then the other alternates.
    std::vector<std::pair<std::string, std::string>> paths;  // (label, path)
    const std::string fingerprint = renderer_->describe();
    for (size_t i = 0; i < spec.alternates.size(); ++i)
      if (!spec.alternates[i].renderer.empty() && fingerprint.find(spec.alternates[i].renderer) != std::string::npos)
        paths.push_back({"alt" + std::to_string(i + 1), spec.alternates[i].path});
    paths.push_back({"", spec.golden});
    for (size_t i = 0; i < spec.alternates.size(); ++i)
      if (spec.alternates[i].renderer.empty()) paths.push_back({"alt" + std::to_string(i + 1), spec.alternates[i].path});
    for (const auto& [label, path] : paths) {
      auto it = goldens_.find(path);
      if (it == goldens_.end()) {
        Image img;
        std::string why;
        if (!read_image(path, img, why)) {
          r.verdict = Verdict::error;
          r.message = "the expected image cannot be read (" + why + "): tell your instructor";
          return false;
        }
        it = goldens_.emplace(path, std::move(img)).first;
      }
      out.push_back({label, it->second, image_format_of(path) == ImageFormat::png});
    }
  }
  r.phases.golden = ms_since(t0);
  return true;
}

CaseResult GradeWorker::run_case(const JobSpec& job) {
  const CaseSpec& spec = job.graded->spec;
  CaseResult r;
  r.name = spec.name;
  r.file = spec.file;
  // The renderer keeps every program it built (and llvmpipe its JIT code): over a
  // class that is hundreds of programs no later job uses, and the worker's
  // address space grows towards the memory limit (~2 MB per program measured).
  // A fresh renderer between two students' exercises after kRecycleAfter jobs
  // bounds it, for one context creation (~4 ms).
  constexpr int kRecycleAfter = 48;
  if (renderer_ && served_ >= kRecycleAfter && job.files != last_files_) {
    renderer_.reset();
    references_.clear();
    tried_ = false;
  }
  if (!tried_) {
    tried_ = true;
    served_ = 0;
    // A submission that crashes the driver must not leave a core file of the
    // worker's ~1 GB address space in the grader's folder.
    rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);
    if (!std::getenv("LP_NUM_THREADS")) {
      // The pool already runs one worker per core: llvmpipe's own rasteriser
      // threads on top only contend for the same cores (and each costs stack and
      // a malloc arena of address space). Same pixels whatever the count.
      unsigned cores = std::thread::hardware_concurrency();
      int threads = std::max(1, static_cast<int>(cores ? cores : 1) / std::max(1, jobs_));
      ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
      ::mallopt(M_ARENA_MAX, 2);
    }
    renderer_ = make_renderer(RendererConfig{}, renderer_error_);
  }
  ++served_;
  last_files_ = job.files;
  if (!renderer_) {
    r.verdict = Verdict::error;
    r.message = "cannot render: " + renderer_error_;
    return r;
  }
  r.renderer = renderer_->describe();
  std::vector<Expected> wants;
  if (!expected(job, wants, r)) return r;

  Image theirs;
  if (!render_spec(spec, &job.files->vertex, &job.files->fragment, theirs, r)) return r;

  // The first expected image that passes, else the closest (fewest failing pixels).
  auto t1 = Clock::now();
  size_t chosen = 0;
  Comparison c;
  for (size_t i = 0; i < wants.size(); ++i) {
    Comparison ci = compare_images(theirs, wants[i].image, spec.tolerance, wants[i].is8);
    bool better = i == 0 || ci.outcome == CompareOutcome::pass ||
                  (ci.outcome == CompareOutcome::fail && c.outcome == CompareOutcome::fail &&
                   ci.metrics.failing_pixels < c.metrics.failing_pixels);
    if (better) {
      c = std::move(ci);
      chosen = i;
    }
    if (c.outcome == CompareOutcome::pass || c.outcome == CompareOutcome::nonfinite) break;
  }
  r.phases.compare = ms_since(t1);
  const Image& want = wants[chosen].image;
  const bool is8 = wants[chosen].is8;
  r.metrics = metrics_of(c);
  r.message = c.message;
  switch (c.outcome) {
    case CompareOutcome::pass: r.verdict = Verdict::pass; break;
    case CompareOutcome::fail: r.verdict = Verdict::fail; break;
    case CompareOutcome::nonfinite: r.verdict = Verdict::nonfinite; break;
    case CompareOutcome::error: r.verdict = Verdict::error; break;
  }
  // Only a failing image needs more work: a pass means the render is not blank
  // (compare_images fails a constant render) and its report shows the expected
  // image alone. Encoding PNGs was 40 % of a warm-cache job, so a passing case
  // writes none of its own.
  Image shown;
  if (r.verdict != Verdict::pass) shown = is8 ? quantize_8bit(visible_nonfinite(theirs)) : visible_nonfinite(theirs);
  if (c.outcome == CompareOutcome::fail && is_constant(is8 ? shown : quantize_8bit(theirs))) {
    r.diagnostics.push_back(Diagnostic{job.files->fragment.display, 0, 0, Severity::error, grade_rules::kConstant,
                                       "your render is one flat colour: a blank or constant image earns nothing"});
  } else if (c.outcome == CompareOutcome::fail) {
    describe_difference(shown, want, spec, r);
  }

  if (!job.image_dir.empty()) {
    auto t2 = Clock::now();
    std::error_code ec;
    // The expected image is the same for every student: written once, shared.
    if (!job.expected_dir.empty()) {
      fs::create_directories(job.expected_dir, ec);
      const std::string label = wants[chosen].label;
      std::string path = (fs::path(job.expected_dir) / (job.image_base + (label.empty() ? "" : "." + label) + ".png")).string();
      write_once(path, want);
      r.written.push_back(path);
    }
    if (r.verdict != Verdict::pass) {
      fs::create_directories(job.image_dir, ec);
      fs::path dir(job.image_dir);
      std::string why;
      std::string yours = (dir / (job.image_base + ".yours.png")).string();
      if (write_image(yours, shown, why)) r.written.push_back(yours);
      if (shown.width == want.width && shown.height == want.height && shown.channels == want.channels) {
        std::string diff = (dir / (job.image_base + ".diff.png")).string();
        if (write_image(diff, amplified_difference(shown, want, 8.0f), why)) r.written.push_back(diff);
      }
    }
    r.phases.write = ms_since(t2);
  }
  return r;
}

CaseResult GradeWorker::run_lint(const JobSpec& job) {
  CaseResult r;
  r.name = std::string(grade_rules::kLintPrefix) + job.exercise->name;
  r.verdict = Verdict::pass;
#ifdef SC_GRADE_HAVE_LINT
  const StageFile& v = job.files->vertex;
  const StageFile& f = job.files->fragment;
  // #include would let a submission make the linter read (and quote) the
  // grader's files: refuse it instead of linting.
  for (const StageFile* s : {&v, &f})
    if (s->submitted && s->text.find("#include") != std::string::npos) {
      r.diagnostics.push_back(make_warning(s->display, 0, 0, "grade-include",
                                           "#include is not allowed in a submission; not linted"));
      return r;
    }
  if (!lint_->linter) {
    lint::LintOptions opt;
    opt.find_config = false;  // a config file near the grading copies is not the instructor's
    lint_->linter = std::make_unique<lint::Linter>(opt);
  }
  const CaseSpec& spec = job.exercise->cases.front().spec;
  std::string vp = v.submitted ? v.path : spec.objects[0].shaders.vertex;
  std::string fp = f.submitted ? f.path : spec.objects[0].shaders.fragment;
  lint::LintResult lr = lint_->linter->lint_pair(vp, fp);
  auto replace_all = [](std::string& s, const std::string& from, const std::string& to) {
    if (from.empty()) return;
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  };
  for (Diagnostic& d : lr.diagnostics) {
    // Messages may name the other file of the pair (interface rules): by its student name too.
    if (v.submitted) replace_all(d.message, v.path, v.display);
    if (f.submitted) replace_all(d.message, f.path, f.display);
    // Findings on the grading copies are shown on the student's own file names;
    // findings on the lab's files (a vertex shader they did not write) are dropped.
    if (v.submitted && d.file == v.path) d.file = v.display;
    else if (f.submitted && d.file == f.path) d.file = f.display;
    else continue;
    r.diagnostics.push_back(std::move(d));
  }
  r.message = std::to_string(r.diagnostics.size()) + " lint finding" + (r.diagnostics.size() == 1 ? "" : "s");
#else
  r.message = "lint is not available in this build";
#endif
  return r;
}

}  // namespace sc::grade
