// JUnit XML for CI systems (Jenkins, GitLab's artifacts:reports:junit): one
// testsuite, one testcase per case. How each verdict appears is kVerdicts'
// `junit` column: <failure> (wrong image, compile/link error), <error> (could
// not be checked, timeout, crash) or <skipped> (unsupported, interrupted).
#pragma once
#include <string>
#include <vector>

#include "run/case_result.h"

namespace sc {

struct JunitContext {
  std::string suite_name = "shadercheck";
  std::string timestamp;  // ISO 8601 local time, no zone (JUnit's xs:dateTime); "" = now
  std::string hostname;   // "" = this machine's
};

// classname is `shadercheck.<folder of the case file, dotted>` so that Jenkins
// and GitLab group cases by folder; the case name is the testcase name. Files a
// case wrote (render, difference image) are attached with [[ATTACHMENT|path]]
// lines (Jenkins' attachments plugin, GitLab).
std::string run_report_junit(const std::vector<CaseResult>& results, const Summary& summary,
                             const JunitContext& context = {});

// "shadercheck.cases.specular" for "cases/specular/x.yaml".
std::string junit_classname(const std::string& case_file);

}  // namespace sc
