// What a worker process does for one job: render one case with one student's
// shaders, get the expected image (the stored golden, or the reference shaders
// rendered with the same case in this same process), compare, and write the
// images for the student's report. A second kind of job lints one student's
// exercise. Runs only inside run_pool's workers: the renderer is created lazily
// there, never in the parent.
//
// The result travels back as a CaseResult. Grade-specific findings ride in it
// as diagnostics with "grade-*" rule ids (grade_rules below), which the parent
// reads to score: the parent never looks at anything the student's code could
// print, only at what this code computed.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "grade/assignment.h"
#include "grade/submission.h"
#include "render/renderer.h"
#include "report/case_result.h"

namespace sc::grade {

namespace grade_rules {
inline constexpr const char* kConstant = "grade-constant-render";  // blank/flat render: earns nothing
inline constexpr const char* kDarker = "grade-darker";             // where it differs, darker than expected
inline constexpr const char* kBrighter = "grade-brighter";
inline constexpr const char* kColour = "grade-colour";             // about as bright, wrong hue
inline constexpr const char* kShape = "grade-shape";               // coverage differs (object vs background)
inline constexpr const char* kInterface = "grade-interface";       // uniforms that do not fit the lab's
inline constexpr const char* kMemory = "grade-memory";             // out of memory twice, caches dropped
inline constexpr const char* kLintPrefix = "lint:";                // CaseResult::name of a lint job
}  // namespace grade_rules

struct JobSpec {
  const Exercise* exercise = nullptr;
  const GradedCase* graded = nullptr;  // null for a lint job
  const ExerciseFiles* files = nullptr;
  bool reference = false;        // Assignment::Expected::reference
  std::string image_dir;         // where the report's images go; "" = none (hidden cases)
  std::string image_base;        // file name stem for this case's images
  std::string expected_dir;      // where the shared copies of expected images go (written once each)
};

class GradeWorker {
 public:
  // `jobs`: how many workers share the machine (sizes llvmpipe's thread count).
  explicit GradeWorker(int jobs = 1);
  ~GradeWorker();
  CaseResult run(const JobSpec& job);

 private:
  CaseResult run_case(const JobSpec& job);
  CaseResult run_lint(const JobSpec& job);
  bool render_spec(const CaseSpec& spec, const StageFile* vertex, const StageFile* fragment, Image& out,
                   CaseResult& r);
  struct Expected {
    std::string label;  // "" for the main golden or the reference, else "alt1", "alt2", ...
    Image image;
    bool is8 = false;
  };
  // The reference render, or every golden that applies on this renderer (most
  // specific first, as `run` tries them).
  bool expected(const JobSpec& job, std::vector<Expected>& out, CaseResult& r);

  std::unique_ptr<Renderer> renderer_;
  std::string renderer_error_;
  bool tried_ = false;
  int jobs_ = 1;
  int served_ = 0;                        // jobs since the renderer was made
  const ExerciseFiles* last_files_ = nullptr;
  std::map<std::string, Image> goldens_, references_;  // per worker lifetime
  struct LintState;
  std::unique_ptr<LintState> lint_;
};

// True when this build can lint (the lint layer was present at configure time).
bool lint_available();

}  // namespace sc::grade
