// CaseResult <-> JSON: the --json report and the worker-to-parent messages.
#pragma once
#include <string>
#include <vector>

#include "run/case_result.h"

namespace sc {

std::string case_result_to_json(const CaseResult& r);  // one line
bool case_result_from_json(const std::string& text, CaseResult& out, std::string& error);

// {"cases": [...], "summary": {...}}, pretty-printed.
std::string run_report_json(const std::vector<CaseResult>& results, const Summary& summary);

}  // namespace sc
