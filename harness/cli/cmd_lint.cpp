// `shadercheck lint`: the linter's command line. Parsing and printing only; the work
// is in lint/lint.h.
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "core/exit_status.h"
#include "core/text_util.h"
#include "lint/lint.h"
#include "lint/output.h"

namespace sc {

int cmd_lint(int argc, char** argv) {
  CLI::App app{"Check GLSL shaders with glslang and lighting-aware rules.\n"
               "A vertex and a fragment shader with the same stem in one folder are linked as a pair.",
               "shadercheck lint"};
  std::vector<std::string> paths, includes, cases;
  std::string vertex, fragment, stage, config, format = "text", fail_on = "error", output, root;
  bool mesa = false, no_config = false, list_rules = false;
  app.add_option("paths", paths, "shader files or folders");
  app.add_option("--vertex", vertex, "vertex shader of a pair (with --fragment)");
  app.add_option("--fragment", fragment, "fragment shader of a pair (with --vertex)");
  app.add_option("--stage", stage, "treat every file as this stage: vertex | fragment");
  app.add_option("-I,--include-dir", includes, "folder searched for #include files (repeatable)")->allow_extra_args(false);
  app.add_flag("--mesa", mesa, "also compile and link through Mesa (libOSMesa.so.8) and merge its messages");
  app.add_option("--cases", cases, "case file or folder: check its uniform bindings against the shaders (repeatable)")->allow_extra_args(false);
  app.add_option("--config", config, "lint config file (default: nearest .shadercheck-lint.yaml upward)");
  app.add_flag("--no-config", no_config, "ignore .shadercheck-lint.yaml files");
  app.add_option("--format", format, "text | json | sarif | github | junit (with --list-rules: text | markdown | json)");
  app.add_option("--fail-on", fail_on, "exit 1 when a finding at or above this severity is found: note | warning | error (default error)");
  app.add_option("-o,--output", output, "write the report to this file instead of standard output");
  app.add_option("--root", root, "repository root for SARIF/GitHub paths (default: $GITHUB_WORKSPACE, the .git folder, or cwd)");
  app.add_flag("--list-rules", list_rules, "print every rule's id, default severity and doc");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? to_int(ExitStatus::ok) : to_int(ExitStatus::usage);
  }
  auto usage = [&](const std::string& msg) {
    std::cerr << "shadercheck lint: error: " << msg << "\n";
    return to_int(ExitStatus::usage);
  };
  auto emit = [&](const std::string& text) {
    if (output.empty()) {
      std::cout << text;
      return true;
    }
    std::string err;
    if (!write_file_atomic(output, text, &err)) {
      std::cerr << "shadercheck lint: error: cannot write " << output << ": " << err << "\n";
      return false;
    }
    return true;
  };

  if (list_rules) {
    std::string text;
    if (!lint::format_rule_list(format, text)) return usage("--list-rules --format must be text, markdown or json");
    return emit(text) ? to_int(ExitStatus::ok) : to_int(ExitStatus::usage);
  }
  lint::Format fmt;
  if (!lint::parse_format(format, fmt)) return usage("unknown --format '" + format + "' (text, json, sarif, github, junit)");
  Severity threshold;
  if (!parse_severity(fail_on, threshold)) return usage("--fail-on must be note, warning or error");
  lint::LintOptions opt;
  opt.include_dirs = includes;
  opt.mesa = mesa;
  opt.config_path = config;
  opt.find_config = !no_config;
  if (!stage.empty()) {
    if (!lint::parse_stage(stage, opt.stage)) return usage("--stage must be vertex or fragment");
    opt.stage_override = true;
  }
  if (vertex.empty() != fragment.empty()) return usage("--vertex and --fragment go together");
  if (paths.empty() && vertex.empty() && cases.empty()) return usage("nothing to lint: give shader files or folders (see --help)");

  lint::Linter linter(opt);
  lint::LintResult result;
  if (!vertex.empty()) result.merge(linter.lint_pair(vertex, fragment));
  if (!paths.empty()) result.merge(linter.lint_paths(paths));
  if (!cases.empty()) result.merge(linter.lint_cases(cases));

  lint::ReportOptions ro;
  ro.fail_on = threshold;
  ro.root = root;
  if (!emit(lint::format_report(result, fmt, ro))) return to_int(ExitStatus::usage);
  if (fmt != lint::Format::text && result.suppressed)
    std::cerr << "shadercheck lint: " << result.suppressed << " findings suppressed by NOLINT\n";
  if (result.setup_error) return to_int(ExitStatus::usage);
  return lint::fails(result.diagnostics, threshold) ? to_int(ExitStatus::failed) : to_int(ExitStatus::ok);
}

}  // namespace sc
