#include "grade/grade_job.h"

#include <unistd.h>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/elapsed.h"
#include "core/rule_ids.h"
#include "core/text_util.h"
#include "explain/explain.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "lint/lint.h"
#include "run/case_images.h"
#include "run/draw_case.h"

namespace fs = std::filesystem;

namespace sc::grade {
namespace {

// Everything that goes back to the parent must be valid UTF-8 (the JSON writer
// throws otherwise), and compiler messages quote the student's bytes.
void clean_strings(CaseResult& r) {
  r.message = valid_utf8(r.message);
  for (Diagnostic& d : r.diagnostics) {
    d.message = valid_utf8(d.message);
    d.file = valid_utf8(d.file);
  }
}

// A shared image (a case's expected one) is written by the first worker that needs it.
// write_image writes through a name unique to its process and renames, so two workers
// writing it at once never interleave; a second temporary here left a doubled name
// behind when a worker was killed mid-write.
void write_once(const std::string& path, const Image& img) {
  std::error_code ec;
  if (fs::exists(path, ec)) return;
  std::string why;
  write_image(path, img, why);
}

// Says where and how the student's image differs, as a note they can act on.
void describe_difference(const Image& theirs, const Image& want, const CaseSpec& spec, CaseResult& r) {
  if (theirs.width != want.width || theirs.height != want.height || theirs.channels < 3 || want.channels < 3) return;
  const double limit = spec.tolerance.threshold;
  long n = 0, shape = 0;
  double delta = 0;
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
    r.diagnostics.push_back(Diagnostic{file, 0, 0, Severity::note, rule_id::kGradeShape,
                                       std::string("the object's outline differs from the expected image ") + where +
                                           ": check the model/view/projection order and gl_Position"});
  } else if (delta < -0.02) {
    r.diagnostics.push_back(Diagnostic{file, 0, 0, Severity::note, rule_id::kGradeDarker,
                                       std::string("your image is darker than expected ") + where + ", by " + amount +
                                           " on average: a light term may be missing, too weak or clamped away"});
  } else if (delta > 0.02) {
    r.diagnostics.push_back(Diagnostic{file, 0, 0, Severity::note, rule_id::kGradeBrighter,
                                       std::string("your image is brighter than expected ") + where + ", by " +
                                           amount + " on average: a term may be added twice, too strong or unclamped"});
  } else {
    r.diagnostics.push_back(Diagnostic{file, 0, 0, Severity::note, rule_id::kGradeColour,
                                       std::string("your image has the wrong colour ") + where +
                                           ": a colour or material term may be taken from the wrong uniform"});
  }
}

// The object's pixels (those not the clear colour) all one colour, where the
// expected image shades them: no lighting reached the image, whatever share of
// pixels happens to fall within the tolerance.
bool flat_where_shaded(const Image& theirs, const Image& want, const CaseSpec& spec) {
  if (theirs.width != want.width || theirs.height != want.height || theirs.channels < 3 || want.channels < 3)
    return false;
  auto spread = [&](const Image& img, long& object) {
    double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
    object = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        bool clear = true;
        for (int c = 0; c < 3; ++c) clear = clear && std::fabs(img.at(x, y, c) - spec.clear[c]) <= 1.0 / 255;
        if (clear) continue;
        ++object;
        for (int c = 0; c < 3; ++c) {
          double v = std::min(1.0, std::max(0.0, static_cast<double>(img.at(x, y, c))));
          lo[c] = std::min(lo[c], v), hi[c] = std::max(hi[c], v);
        }
      }
    double s = 0;
    for (int c = 0; c < 3; ++c) s = std::max(s, hi[c] - lo[c]);
    return object ? s : 0.0;
  };
  long theirs_object = 0, want_object = 0;
  const double theirs_spread = spread(theirs, theirs_object), want_spread = spread(want, want_object);
  return theirs_object > 0 && want_object > 0 && theirs_spread <= 1.5 / 255 && want_spread > 16.0 / 255;
}

}  // namespace

struct GradeWorker::LintState {
  std::unique_ptr<lint::Linter> linter;
};

GradeWorker::GradeWorker(const WorkerSetup& setup)
    : renderer_(setup), lint_(std::make_unique<LintState>()) {}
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
      gl_ = nullptr;
      references_.clear();
      goldens_.clear();
      r = job.graded ? run_case(job) : run_lint(job);
    }
  } catch (const std::bad_alloc&) {
    r = CaseResult{};
    r.name = job.graded ? job.graded->spec.name : std::string(grade_rules::kLintPrefix) + job.exercise->name;
    r.file = job.graded ? job.graded->spec.file : "";
    r.verdict = Verdict::error;
    r.message = "grading ran out of memory (the worker's --memory-limit) twice on this case";
    r.diagnostics.push_back(make_error(job.files->fragment.display, 0, 0, rule_id::kGradeMemory,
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
  if (draw_case(*gl_, spec, main, out, r)) return true;
  // A uniform of the wrong type is the submission's fault, not the case file's.
  bool interface_error = false;
  for (size_t i = before; i < r.diagnostics.size(); ++i)
    if (r.diagnostics[i].rule == rule_id::kUniformType) {
      r.diagnostics[i].rule = rule_id::kGradeInterface;
      interface_error = true;
    }
  if (interface_error && r.verdict == Verdict::error) {
    r.verdict = Verdict::fail;
    r.message = "your shaders declare uniforms that do not fit the values the lab sets (see the messages)";
  }
  return false;
}

bool GradeWorker::check(const JobSpec& job, const Image& theirs, GoldenMatch& m, std::string& label, bool& is8,
                        CaseResult& r) {
  const CaseSpec& spec = job.graded->spec;
  if (job.reference) {
    auto t0 = Clock::now();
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
    r.phases.golden = ms_since(t0);
    m = match_images({ExpectedImage{&it->second, false}}, theirs, spec.tolerance);
    label.clear();
    is8 = false;
  } else {
    const std::vector<GoldenCandidate> candidates = golden_candidates(spec, gl_->describe());
    m = match_goldens(spec, candidates, theirs, goldens_);
    r.phases.golden = m.golden_ms;
    if (m.has_problem) {
      r.verdict = Verdict::error;
      r.message = "the expected image cannot be read (" + m.message + "): tell your instructor";
      return false;
    }
    label = m.chosen >= 0 ? candidates[m.chosen].label : "";
    is8 = m.chosen >= 0 ? candidates[m.chosen].is8 : true;
  }
  r.phases.compare = m.compare_ms;
  return true;
}

bool GradeWorker::ensure_renderer(const JobSpec& job, CaseResult& r) {
  // The renderer keeps every program it built (and llvmpipe its JIT code): over a
  // class that is hundreds of programs no later job uses, and the worker's
  // address space grows towards the memory limit (~2 MB per program measured).
  // A fresh renderer between two students' exercises after kRecycleAfter jobs
  // bounds it, for one context creation (~4 ms).
  constexpr int kRecycleAfter = 48;
  if (gl_ && served_ >= kRecycleAfter && job.files != last_files_) {
    renderer_.reset();
    gl_ = nullptr;
    references_.clear();
  }
  if (!gl_) {
    served_ = 0;
    std::string why;
    gl_ = renderer_.get(why);
    if (!gl_) {
      r.verdict = Verdict::error;
      r.message = "cannot render: " + why;
      return false;
    }
  }
  ++served_;
  last_files_ = job.files;
  r.renderer = gl_->describe();
  r.backend = gl_->facts().backend;
  return true;
}

CaseResult GradeWorker::run_explain(const JobSpec& job) {
  const CaseSpec& spec = job.graded->spec;
  CaseResult r;
  r.name = spec.name + grade_rules::kExplainSuffix;
  r.file = spec.file;
  if (!ensure_renderer(job, r)) return r;
  Image theirs;
  if (!render_spec(spec, &job.files->vertex, &job.files->fragment, theirs, r)) return r;
  r.diagnostics.clear();  // the case job has reported them
  // The image the case job compared with (golden or reference render).
  GoldenMatch m;
  std::string label;
  bool is8 = true;
  CaseResult scratch;
  if (!check(job, theirs, m, label, is8, scratch)) return r;
  const Image* expected = m.golden;
  if (!expected && job.reference) expected = &references_.at(spec.name);
  // Which line of the student's files is wrong, verified by rendering (explain/explain.h).
  StudentStage vs{job.files->vertex.display, job.files->vertex.text};
  StudentStage fs{job.files->fragment.display, job.files->fragment.text};
  ExplainRequest in;
  in.reference = &spec;
  in.vertex = job.files->vertex.submitted ? &vs : nullptr;
  in.fragment = job.files->fragment.submitted ? &fs : nullptr;
  in.theirs = &theirs;
  in.expected = expected;
  in.expected_is8 = is8;
  Explanation e = explain_submission(*gl_, in);
  r.verdict = Verdict::pass;
  if (e.ran) r.diagnostics.push_back(explanation_note(e, in.fragment ? fs.file : vs.file));
  return r;
}

CaseResult GradeWorker::run_case(const JobSpec& job) {
  const CaseSpec& spec = job.graded->spec;
  CaseResult r;
  r.name = spec.name;
  r.file = spec.file;
  if (job.explain) return run_explain(job);
  if (!ensure_renderer(job, r)) return r;

  Image theirs;
  if (!render_spec(spec, &job.files->vertex, &job.files->fragment, theirs, r)) return r;
  GoldenMatch m;
  std::string label;
  bool is8 = true;
  if (!check(job, theirs, m, label, is8, r)) return r;
  const Comparison& c = m.comparison;
  // Identical by digest: the golden was not decoded, and holds exactly the render.
  Image identical;
  if (!m.golden) identical = is8 ? quantize_8bit(theirs) : theirs;
  const Image& want = m.golden ? *m.golden : identical;
  r.verdict = m.verdict;
  r.message = m.message;
  r.metrics = match_metrics(m, theirs, spec.tolerance);
  // Only a failing image needs more work: a pass means the render is not blank
  // (compare_images fails a constant render) and its report shows the expected
  // image alone. Encoding PNGs was 40 % of a warm-cache job, so a passing case
  // writes none of its own.
  Image shown;
  if (r.verdict != Verdict::pass) shown = shown_render(theirs, is8);
  if (c.outcome == CompareOutcome::fail && is_constant(is8 ? shown : quantize_8bit(theirs))) {
    r.diagnostics.push_back(Diagnostic{job.files->fragment.display, 0, 0, Severity::error, rule_id::kGradeConstantRender,
                                       "your render is one flat colour: a blank or constant image earns nothing"});
  } else if (c.outcome == CompareOutcome::fail) {
    if (flat_where_shaded(shown, want, spec))
      r.diagnostics.push_back(Diagnostic{job.files->fragment.display, 0, 0, Severity::error, rule_id::kGradeFlatObject,
                                         "the cube is one flat colour where the expected image is shaded: no "
                                         "lighting reaches your image, and a flat cube earns nothing"});
    describe_difference(shown, want, spec, r);
  }

  if (!job.image_dir.empty()) {
    auto t2 = Clock::now();
    std::error_code ec;
    // The expected image is the same for every student: written once, shared.
    if (!job.expected_dir.empty()) {
      fs::create_directories(job.expected_dir, ec);
      std::string path = (fs::path(job.expected_dir) / (job.image_base + (label.empty() ? "" : "." + label) + ".png")).string();
      write_once(path, want);
      r.written.push_back(path);
    }
    if (r.verdict != Verdict::pass) {
      fs::create_directories(job.image_dir, ec);
      const fs::path dir(job.image_dir);
      write_case_image((dir / (job.image_base + ".yours.png")).string(), shown, r);
      if (same_shape(shown, want)) write_case_image((dir / (job.image_base + ".diff.png")).string(), shown_difference(shown, want), r);
    }
    r.phases.write = ms_since(t2);
  }
  return r;
}

CaseResult GradeWorker::run_lint(const JobSpec& job) {
  CaseResult r;
  r.name = std::string(grade_rules::kLintPrefix) + job.exercise->name;
  r.verdict = Verdict::pass;
  const StageFile& v = job.files->vertex;
  const StageFile& f = job.files->fragment;
  // #include would let a submission make the linter read (and quote) the
  // grader's files: refuse it instead of linting.
  for (const StageFile* s : {&v, &f})
    if (s->submitted && s->text.find("#include") != std::string::npos) {
      r.diagnostics.push_back(make_warning(s->display, 0, 0, rule_id::kGradeInclude,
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
  return r;
}

}  // namespace sc::grade
