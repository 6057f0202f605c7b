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

// A shard's report (run --shard K/N): the same, plus
// "shard": {"index": K, "count": N, "found": M, "positions": [...]}, where positions
// gives each case's place among the M case files an unsharded run would report.
struct ShardReportInfo {
  int index = 0, count = 1;  // index from 1, as --shard says it
  size_t found = 0;
  std::vector<size_t> positions;  // parallel to the results
};
std::string shard_report_json(const std::vector<CaseResult>& results, const Summary& summary,
                              const ShardReportInfo& shard, const std::string& renderer_spec = "");

// Reads a run report back (for merge). `shard` is filled when it has one; `has_shard` says so.
struct RunReport {
  std::vector<CaseResult> cases;
  double time_ms = 0;
  bool interrupted = false;
  std::string renderer_spec;  // "" when the report has none
  bool has_shard = false;
  ShardReportInfo shard;
};
bool read_run_report(const std::string& text, RunReport& out, std::string& error);

}  // namespace sc
