// JUnit XML for CI systems: one testsuite, one testcase per case; verdicts other
// than pass become <failure> (wrong image) or <error> (could not be checked).
#pragma once
#include <string>
#include <vector>

#include "core/text_util.h"  // xml_escape
#include "report/case_result.h"

namespace sc {

std::string run_report_junit(const std::vector<CaseResult>& results, const Summary& summary,
                             const std::string& suite_name = "shadercheck");

}  // namespace sc
