// The outcome of one case: what a worker computes, what the parent collects and
// every report prints. Plain data, owned by the run layer; reports read it, the
// worker IPC has its own codec (run/result_codec.h).
#pragma once
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/verdict.h"

namespace sc {

struct CaseMetrics {
  bool present = false;
  double max_error = 0;
  int max_x = -1, max_y = -1, max_channel = -1;
  long failing_pixels = 0, allowed_failing = 0, differing_pixels = 0;
  double rmse = 0, psnr = 0;  // psnr < 0 means infinite (identical images)
  long nonfinite_pixels = 0;
};

// Milliseconds per phase inside the worker (docs/BENCHMARKS.md).
struct CasePhases {
  double load = 0;      // reading shader sources
  double build = 0;     // compile + link (0 when the program was cached)
  double draw = 0;      // draws + glFinish (includes llvmpipe's JIT on a new program)
  double readback = 0;
  double golden = 0;    // reading (or reusing) the golden
  double compare = 0;
  double write = 0;     // --out images, bless
};

// --html: the images a worker wrote for the report, as paths relative to the
// report's folder ("" = not written). Files, never pixels, cross the worker pipe.
struct CaseImages {
  std::string render;  // the render as a PNG (quantised; an EXR golden's render clamped for display)
  std::string golden;  // the golden it was compared with (not-passing cases)
  std::string diff;    // amplified |render - golden|
  std::string mask;    // the comparator's failing pixels (image/compare.h pixel_states)
  bool empty() const { return render.empty() && golden.empty() && diff.empty() && mask.empty(); }
};

struct CaseResult {
  std::string name;
  std::string file;
  Verdict verdict = Verdict::error;
  std::string message;
  Diagnostics diagnostics;       // compiler/linker messages, binding warnings, case-file errors
  CaseMetrics metrics;
  CasePhases phases;
  double time_ms = 0;            // wall time as the parent measured it
  std::vector<std::string> written;  // files written (renders, diffs, goldens)
  std::string renderer;          // GL_RENDERER; GL_VERSION
  CaseImages images;             // --html
  std::vector<std::string> shaders;  // the case's shader files (filled in the parent from the case file)
  std::string backend;           // the context library that drew it: "osmesa", "egl" (RendererFacts::backend)
};

struct Summary {
  int total = 0;
  int counts[kVerdictCount] = {};  // by Verdict
  int failures = 0;                // results whose verdict is_failure
  bool interrupted = false;        // the run was stopped before every case finished
  double time_ms = 0;
};

Summary summarize(const std::vector<CaseResult>& results, double wall_ms);

// What the process returns for these results (the worst verdict's exit class;
// no results at all is a usage error).
ExitStatus exit_status_of(const std::vector<CaseResult>& results);

}  // namespace sc
