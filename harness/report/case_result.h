// The outcome of one case: what every report prints and what a worker sends back
// to the parent. Plain data.
#pragma once
#include <string>
#include <vector>

#include "core/diagnostic.h"

namespace sc {

enum class Verdict { pass, fail, nonfinite, compile_error, link_error, timeout, crash, error };

const char* verdict_name(Verdict v);  // "pass", "compile_error", ...
bool parse_verdict(const std::string& s, Verdict& out);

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
};

bool is_pass(const CaseResult& r);

struct Summary {
  int total = 0;
  int counts[8] = {};  // by Verdict
  double time_ms = 0;
};

Summary summarize(const std::vector<CaseResult>& results, double wall_ms);

}  // namespace sc
