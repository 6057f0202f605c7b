// What one accuracy job (a shader variant on one case) finds in the worker, and
// its trip to the parent inside a CaseResult (the worker pool's only message
// type): the extra fields travel as one note diagnostic with rule
// "accuracy-outcome", written and parsed only here.
#pragma once
#include <string>
#include <vector>

#include "run/case_result.h"

namespace sc {

struct JobOutcome {
  Verdict verdict = Verdict::error;  // against the golden with the case's tolerance (mutate)
  std::string message;
  bool identical = false;            // float render bit-identical to the reference shader's
  bool identical_8bit = false;       // identical after the golden's 8-bit quantisation
  std::vector<bool> passes;          // per comparator (sweep)
  std::vector<double> compare_ms;    // per comparator (sweep)
  double render_ms = 0;              // draw + readback
  double golden_ms = 0;              // decoding the golden PNG (sweep)
};

CaseResult to_case_result(const JobOutcome& o);
// A result the pool made itself (timeout, crash) has no note: `identical` stays false.
JobOutcome from_case_result(const CaseResult& r);

}  // namespace sc
