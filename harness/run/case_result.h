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
