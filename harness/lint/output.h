// Report formats for lint results. Each returns the whole document as text; the CLI
// decides where it goes.
//   text    file:line:col: severity: message [rule-id], the source line and a caret
//   json    {"diagnostics": [...], "summary": {...}}
//   sarif   SARIF 2.1.0 for GitHub code scanning (rules with descriptions and help,
//           repository-relative URIs, regions)
//   github  workflow commands (::error file=...,line=...::message), escaped
//   junit   one testcase per linted file; findings at or above --fail-on are failures
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "lint/lint.h"

namespace sc::lint {

enum class Format { text, json, sarif, github, junit };
bool parse_format(const std::string& name, Format& out);

struct RuleInfo {
  std::string id;
  Severity severity;
  std::string doc, help;
};
// Every rule of the registry, then the tool finding ids (compile, link, ...).
std::vector<RuleInfo> all_rule_infos(bool include_tool_ids);

struct ReportOptions {
  Severity fail_on = Severity::error;
  std::string root;       // repository root for SARIF / GitHub paths ("" = find it: $GITHUB_WORKSPACE, .git, cwd)
  std::string tool_version = "0.1.0";
  bool color = false;     // text: SGR colours (the CLI decides: --color, NO_COLOR, a terminal)
};

std::string format_report(const LintResult& r, Format f, const ReportOptions& options);
std::string format_text(const LintResult& r, std::map<std::string, std::string>& sources, bool color = false);
std::string format_summary(const LintResult& r);  // "2 errors, 1 warning ... (1 suppressed)"
std::string format_json(const LintResult& r);
std::string format_sarif(const LintResult& r, const ReportOptions& options);
std::string format_github(const LintResult& r, const ReportOptions& options);
std::string format_junit(const LintResult& r, const ReportOptions& options);

// --list-rules: "text" (aligned columns), "markdown" (the README table) or "json".
bool format_rule_list(const std::string& format, std::string& out);


}  // namespace sc::lint
