// Which part of a student's shader is wrong, measured rather than guessed: the one
// explain path of run, watch and grade (docs/GRADING.md, "Which term is wrong").
//
//  1. Edits of the student's own file (explain/repairs.h: the inverse of each mistake
//     operator, a term put back, a subtraction reversed, a constant restored to the
//     reference's value, ...) are rendered; the first whose render matches the
//     expected image within the case's tolerance is reported at its line and column:
//     "specular.frag:23:28: note: likely cause (ambient): `0.8` here; with `0.1` your
//     render matches the expected image (verified by rendering)". When no single edit
//     does, pairs of the edits that came closest are tried (two mistakes).
//  2. Otherwise the reference shaders are rendered with one candidate mistake each
//     (explain/mutant_match.h) and the closest is named, at the student's line that
//     does the same job when one is found; of mistakes that give the same image, the
//     one the student's code can contain comes first.
//  3. Otherwise the note says that no single cause fits.
//
// Bounded by a count of rendered candidates, never by time: the same inputs always
// give the same explanation, on a loaded machine or an idle one.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "cases/case_spec.h"
#include "core/diagnostic.h"
#include "core/image.h"
#include "render/renderer.h"

namespace sc {

// Rendered candidates per explanation, all kinds together, for the lab's shaders.
inline constexpr int kExplainCandidates = 300;

// Each candidate is a compile of the edited shader: on llvmpipe with Mesa's shader cache
// cold, about 0.1 s plus 0.5 ms per token (measured: materials.frag, 200 tokens, 0.17 s a
// candidate; multiple_lights.frag, 871 tokens, 0.58 s). So a larger shader gets fewer
// candidates, by its token count alone (deterministic, whatever the load): `max_candidates`
// up to 200 tokens, then as many as cost the same (112 for multiple_lights.frag, about a
// minute with a cold cache).
inline int explain_candidates(int max_candidates, size_t tokens) {
  const double scaled = static_cast<double>(max_candidates) * 400.0 / (static_cast<double>(tokens) + 200.0);
  return scaled < max_candidates ? static_cast<int>(scaled) : max_candidates;
}

// The time limit of a job that explains a failing case: 6x the case's, at least 300 s.
// A safety net against a broken renderer, never reached by the work the candidate count
// allows (about a minute of compiles at most, five times that at a load of 5): an
// explanation cut by time would depend on the machine's load.
inline double explain_time_limit_s(double case_timeout_s) {
  return case_timeout_s * 6 > 300.0 ? case_timeout_s * 6 : 300.0;
}

// One stage the student wrote: the name they know it by, and its text.
struct StudentStage {
  std::string file;
  std::string text;
};

struct ExplainRequest {
  // The case with its own (reference) shaders in objects[0]. When the case's own
  // shaders are the ones under test (run without --vertex/--fragment), they are also
  // the student's: only the edits that need no reference are tried.
  const CaseSpec* reference = nullptr;
  const StudentStage* vertex = nullptr;    // the student's stages; null: the case's own is drawn
  const StudentStage* fragment = nullptr;
  bool reference_is_student = false;
  const Image* theirs = nullptr;           // the student's render
  const Image* expected = nullptr;         // the image the verdict compared it with; null: the reference's render
  bool expected_is8 = false;               // a PNG golden: renders are quantised as it stores them
  int max_candidates = kExplainCandidates;
};

struct Cause {
  std::string term;     // cause_terms() entry
  std::string phrase;   // for the student
  std::string file;     // where in the student's files ("" and 0 when no line is known)
  int line = 0, column = 0;
};

struct Explanation {
  bool ran = false;        // false: nothing to compare (no reference render, no candidates)
  bool found = false;      // a cause is named
  bool verified = false;   // an edit of the student's file makes the render pass
  std::vector<Cause> causes;  // found: the cause, and a second one when two edits were needed
  // Other mistakes that give the same image as causes[0] (a reversed view vector and a
  // missing specular term both just remove the highlight): named too, distinct terms.
  // For a verified edit: the other term whose names the one edit puts back.
  std::vector<Cause> also;
  std::string evidence;    // the measurement
  int candidates = 0;      // rendered
};

Explanation explain_submission(Renderer& renderer, const ExplainRequest& request);

// The finding as a note: on the student's line when one is known, rule `cause-TERM`,
// or `cause-none` when nothing fits. `file` is used when the cause has no file.
Diagnostic explanation_note(const Explanation& e, const std::string& file);

}  // namespace sc
