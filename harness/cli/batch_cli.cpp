#include "cli/validators.h"
#include "cli/batch_cli.h"

#include <stdlib.h>
#include <unistd.h>

#include <iostream>
#include <set>
#include <thread>

#include "cli/renderer_option.h"
#include "cli/shard_option.h"
#include "core/exit_status.h"
#include "core/text_util.h"
#include "report/console.h"
#include "report/junit.h"
#include "report/result_json.h"
#include "run/golden_digests.h"
#include "run/interrupt.h"

namespace sc {

void add_batch_options(CLI::App& app, BatchCli& cli) {
  BatchOptions& o = cli.options;
  o.paths = {};
  unsigned cores = std::thread::hardware_concurrency();
  o.pool.jobs = cores ? static_cast<int>(cores) : 1;
  app.add_option("paths", o.paths, "case files or folders (searched recursively for *.yaml)")->required();
  app.add_option("-j,--jobs", o.pool.jobs, "worker processes (default: number of cores)")
      ->check(CLI::Range(1, 256));
  app.add_option("--timeout", o.pool.timeout_s, "time limit per case in seconds (default 10)")
      ->check(finite_range(0.05, 86400.0));
  app.add_option("--vertex", o.vertex_override, "use this vertex shader for every case's main object");
  app.add_option("--fragment", o.fragment_override, "use this fragment shader for every case's main object");
  app.add_option("--json", cli.json_path, "write a JSON report to FILE");
  app.add_option("--junit", cli.junit_path, "write a JUnit XML report to FILE");
  app.add_flag("-q,--quiet", cli.quiet, "print only cases that do not pass, and the summary");
  add_renderer_option(app, o.setup.renderer);
  add_shard_option(app, cli.shard);
  o.setup.memory_limit_mb = kDefaultWorkerMemoryMb;
  app.add_option("--memory-limit", o.setup.memory_limit_mb,
                 "address-space limit per worker in MiB (default " + std::to_string(kDefaultWorkerMemoryMb) +
                     "; 0 = none): a case that needs more is a crash of that case, not of the machine")
      ->check(CLI::Range(0L, 1L << 22));
}

bool parse_or_exit(CLI::App& app, int argc, char** argv, int& status) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    status = app.exit(e);
    return true;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n"
              << "run '" << app.get_name() << " --help' for usage\n";
    status = to_int(ExitStatus::usage);
    return true;
  }
  return false;
}

namespace {

// Re-renders every case on another Gallium driver (e.g. softpipe, which has no
// 65535-iteration loop cap and no JIT) and marks each case whose verdict differs:
// a warning on the case, and the case no longer passes. The parent holds no GL
// context, so the workers forked for the second pass make their own.
void cross_check(const BatchCli& cli, BatchResult& batch) {
  BatchOptions second = cli.options;
  second.lint = false;
  second.run.out_dir.clear();
  second.pool.timeout_s *= 30;  // softpipe draws 20-30x slower than llvmpipe
  second.setup.renderer.driver = cli.cross_check;
  BatchResult other = run_batch(second, [](const CaseResult&, int, int) {});
  if (other.interrupted) {
    batch.interrupted = true;
    return;
  }
  int flips = 0;
  for (size_t i = 0; i < batch.results.size() && i < other.results.size(); ++i) {
    CaseResult& a = batch.results[i];
    const CaseResult& b = other.results[i];
    if (a.verdict == b.verdict) continue;
    ++flips;
    std::string msg = "cross-check: " + std::string(verdict_name(a.verdict)) + " here but " +
                      verdict_name(b.verdict) + " on " + cli.cross_check + " (" + b.message + ")";
    a.diagnostics.push_back(make_warning(a.file, 0, 0, "cross-check", msg));
    std::cout << "CROSS-CHECK: " << a.name << ": " << msg << "\n";
    if (a.verdict == Verdict::pass) {
      a.verdict = Verdict::fail;
      a.message = msg;
    }
  }
  std::cout << "cross-check on " << cli.cross_check << ": " << flips << " of " << batch.results.size()
            << " verdicts differ\n";
}

}  // namespace

int run_batch_cli(BatchCli& cli, const char* command) {
  // Ctrl-C or SIGTERM mid-batch: the workers are stopped, the reports are written
  // for what finished (the rest `interrupted`), and the exit status is 130.
  InterruptScope interrupts;
  if (!resolve_shard_option(command, cli.shard, cli.options.shard, std::cerr)) return to_int(ExitStatus::usage);
  cli.options.run.cache_dir = GoldenDigests::default_dir();
  std::set<std::string> seen;
  BatchResult batch = run_batch(cli.options, [&](const CaseResult& r, int done, int total) {
    if (!cli.quiet || r.verdict != Verdict::pass) print_case_line(std::cout, r, done, total, &seen);
    if (cli.list_written)
      for (const auto& f : r.written) std::cout << "    wrote " << f << "\n";
    std::cout.flush();
  });
  for (const auto& d : batch.problems) std::cerr << format(d) << "\n";
  if (has_errors(batch.problems)) return to_int(ExitStatus::usage);

  if (!cli.cross_check.empty() && !batch.interrupted) cross_check(cli, batch);
  if (cli.refresh_digests)  // after the workers: decoding goldens here cannot disturb a fork
    for (const auto& f : refresh_digest_sidecars(batch.goldens)) std::cout << "wrote " << f << "\n";
  Summary summary = summarize(batch.results, batch.wall_ms);
  if (cli.options.shard.active())
    std::cout << "shard " << cli.options.shard.text() << ": " << batch.results.size() << " of "
              << batch.unsharded_total << " case files\n";
  print_summary(std::cout, batch.results, summary);
  bool report_failed = false;
  std::string why;
  const Shard& shard = cli.options.shard;
  // A shard's report also says where each of its cases goes among all of them, for `shadercheck merge`.
  const std::string json_text =
      shard.active() ? shard_report_json(batch.results, summary,
                                         ShardReportInfo{shard.index + 1, shard.count, batch.unsharded_total,
                                                         batch.positions})
                     : run_report_json(batch.results, summary);
  if (!cli.json_path.empty() && !write_file_atomic(cli.json_path, json_text, &why)) {
    std::cerr << cli.json_path << ": error: cannot write the JSON report: " << why << "\n";
    report_failed = true;
  }
  if (!cli.junit_path.empty() &&
      !write_file_atomic(cli.junit_path, run_report_junit(batch.results, summary, JunitContext{command}), &why)) {
    std::cerr << cli.junit_path << ": error: cannot write the JUnit report: " << why << "\n";
    report_failed = true;
  }
  if (batch.results.empty() && shard.active() && batch.unsharded_total > 0) {
    // A small suite over many shards: this one owns none of the cases, which is not an error.
    std::cout << "shard " << shard.text() << " owns none of the " << batch.unsharded_total << " cases\n";
    return to_int(ExitStatus::ok);
  }
  if (batch.results.empty()) {
    std::cerr << "shadercheck " << command << ": error: no cases found\n";
    return to_int(ExitStatus::usage);
  }
  ExitStatus status = exit_status_of(batch.results);
  if (batch.interrupted) status = ExitStatus::interrupted;
  if (report_failed) status = worse(status, ExitStatus::usage);
  return to_int(status);
}

}  // namespace sc
