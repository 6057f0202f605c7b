// `shadercheck grade ASSIGNMENT --submissions DIR --out DIR`: options only; the
// run itself is grade/grade_run.cpp.
#include <cstdlib>
#include <iostream>
#include <thread>

#include "cli/validators.h"
#include "cli/batch_cli.h"
#include "cli/commands.h"
#include "cli/renderer_option.h"
#include "cli/shard_option.h"
#include "core/exit_status.h"
#include "grade/grade_run.h"

namespace sc {

int cmd_grade(int argc, char** argv) {
  CLI::App app{"Grade a class's shader submissions against an assignment: a gradebook, a report per student "
               "and a class summary. Resumable: run it again after an interruption.",
               "grade"};
  grade::GradeOptions o;
  unsigned cores = std::thread::hardware_concurrency();
  o.jobs = cores ? static_cast<int>(cores) : 1;
  // Gradescope's fixed paths can be moved for tests (options win over the environment).
  if (const char* e = std::getenv("SHADERCHECK_GRADESCOPE_SUBMISSION")) o.gradescope_submission = e;
  if (const char* e = std::getenv("SHADERCHECK_GRADESCOPE_RESULTS")) o.gradescope_results = e;
  bool no_lint = false, no_explain = false, bar = false, plain = false;
  app.add_option("assignment", o.assignment, "the assignment file (YAML, docs/GRADING.md)")->required();
  app.add_option("--submissions", o.submissions, "folder with one folder or .zip per student");
  app.add_option("--out", o.out, "output folder: gradebook.csv, results.json, summary.md, students/*/report.*");
  app.add_flag("--gradescope", o.gradescope,
               "grade one submission in Gradescope's layout: read /autograder/submission, write "
               "/autograder/results/results.json");
  app.add_option("--submission-dir", o.gradescope_submission,
                 "with --gradescope: the submission folder (default /autograder/submission, or "
                 "$SHADERCHECK_GRADESCOPE_SUBMISSION)");
  app.add_option("--results-file", o.gradescope_results,
                 "with --gradescope: the results file (default /autograder/results/results.json, or "
                 "$SHADERCHECK_GRADESCOPE_RESULTS)");
  app.add_option("-j,--jobs", o.jobs, "worker processes (default: number of cores)")->check(CLI::Range(1, 256));
  app.add_option("--timeout", o.timeout_s, "time limit per student and case in seconds (default: the assignment's, 10)")
      ->check(finite_range(0.05, 86400.0));
  app.add_option("--memory-limit", o.memory_limit_mb,
                 "address-space limit per worker in MiB (default 2048; 0 = none)")
      ->check(CLI::Range(0L, 1L << 22));
  app.add_flag("--reference", o.reference,
               "compare with the reference shaders rendered on the fly instead of the stored goldens");
  app.add_flag("--no-lint", no_lint, "leave out the lint findings");
  app.add_flag("!--no-sandbox", o.sandbox, "let workers keep their file, network and process rights");
  app.add_flag("--no-explain", no_explain,
               "do not name the likely cause of failing images (saves rendering candidate mistakes)");
  add_renderer_option(app, o.renderer);
  app.add_flag("--fresh", o.fresh, "ignore the journal in --out and grade everything again");
  app.add_flag("--progress", bar, "always draw the progress bar");
  app.add_flag("--no-progress", plain, "one plain line per finished job, even on a terminal");
  app.add_flag("-q,--quiet", o.quiet, "print only problems and the final line");
  std::string shard;
  add_shard_option(app, shard);
  app.footer(
      "Exit status: 0 graded (whatever the students scored); 2 usage error, invalid assignment, missing\n"
      "golden, or outputs that could not be written.");
  int status = 0;
  if (parse_or_exit(app, argc, argv, status)) return status;
  o.lint = !no_lint;
  o.explain = !no_explain;
  if (!resolve_shard_option("grade", shard, o.shard, std::cerr)) return to_int(ExitStatus::usage);
  if (o.shard.active() && o.gradescope) {
    std::cerr << "shadercheck grade: error: --gradescope grades one submission: it cannot be sharded\n";
    return to_int(ExitStatus::usage);
  }
  o.progress = bar ? 1 : plain ? 0 : -1;
  if (!o.gradescope && o.submissions.empty()) {
    std::cerr << "shadercheck grade: error: --submissions DIR is required (or --gradescope)\n";
    return to_int(ExitStatus::usage);
  }
  return grade::run_grade(o, std::cout, std::cerr);
}

}  // namespace sc
