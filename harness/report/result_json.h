// CaseResult <-> JSON: the --json report and the worker-to-parent messages.
#pragma once
#include <string>
#include <vector>

#include "run/case_result.h"

namespace sc {

std::string case_result_to_json(const CaseResult& r);  // one line
bool case_result_from_json(const std::string& text, CaseResult& out, std::string& error);

// {"renderer_spec": ..., "cases": [...], "summary": {...}}, pretty-printed.
// `renderer_spec`: the --renderer asked for ("auto", "egl:device 1"; left out
// when ""); each case's "backend" says which context drew it.
std::string run_report_json(const std::vector<CaseResult>& results, const Summary& summary,
                            const std::string& renderer_spec = "");

}  // namespace sc
