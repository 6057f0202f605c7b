#include "cli/batch_cli.h"
#include "cli/commands.h"
#include "explain/explain_hook.h"

namespace sc {

int cmd_run(int argc, char** argv) {
  CLI::App app{"Render every case and compare it with its golden image. Never writes goldens.", "shadercheck run"};
  BatchCli cli;
  add_batch_options(app, cli);
  app.add_option("--out", cli.options.run.out_dir,
                 "write each render (NAME.png/.exr) and, for cases that fail, an amplified difference "
                 "image (NAME.diff.png) into DIR");
  app.add_option("--cross-check", cli.cross_check,
                 "re-render every case on this Gallium driver (softpipe: no loop cap, no JIT) and fail the "
                 "cases whose verdict differs");
  app.add_option("--format", cli.format,
                 "console output: text (default), or github: GitHub Actions annotations (::error file=...) on "
                 "each shader's file:line for compile/link errors and lint findings, and on the case file for "
                 "each case that does not pass");
  app.add_option("--using", cli.using_shaders,
                 "run only the cases that draw with one of these shader files (what a pre-commit hook passes: "
                 "the changed shaders); no such case is success")
      ->expected(1, -1);
  bool no_lint = false, explain = false;
  app.add_flag("--explain", explain,
               "for each image that fails, name the likely cause: the case's own shaders are rendered with one "
               "candidate mistake each (a term left out, a factor dropped, a constant changed, ...) and the "
               "closest is reported with how closely it matches (or that none is close)");
  app.add_flag("--no-lint", no_lint, "do not lint the cases' shaders (lint findings are reported, never change a verdict)");
  app.footer(exit_status_footer());
  int status = 0;
  if (parse_or_exit(app, argc, argv, status)) return status;
  cli.options.run.mode = RunMode::check;
  cli.options.lint = !no_lint;
  if (explain) cli.options.run.explain = explain_hook();
  return run_batch_cli(cli, "run");
}

}  // namespace sc
