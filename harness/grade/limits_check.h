// Why the lab's own shaders do not render under the grader's limits, for grade's check
// before anyone is graded (grade_run.cpp; docs/GRADING.md, "A limit too low").
#pragma once
#include <string>

#include "run/case_result.h"

namespace sc {

// The message that stops the run, or "" when the reference's result `r` of case
// `case_name` is no sign of a limit: a crash, a timeout, running out of memory or an error
// is (every student would get it). memory_mb <= 0: no memory limit.
std::string limits_problem(const std::string& case_name, const CaseResult& r, long memory_mb, double timeout_s);

// A case that ended for want of memory or of a renderer under a memory limit (memory_mb > 0):
// the worker's state may be the cause, so grade runs it once more in a fresh worker.
bool out_of_resources(const CaseResult& r, long memory_mb);

}  // namespace sc
