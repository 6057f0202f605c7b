// Options and reporting shared by the rendering commands (run, bless).
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "run/batch.h"

namespace sc {

struct BatchCli {
  BatchOptions options;
  std::string json_path, junit_path;
  bool quiet = false;
  bool list_written = false;  // bless: name every golden written
  bool refresh_digests = false;  // bless: rewrite the goldens' digest sidecars afterwards
  std::string cross_check;       // run: re-render every case on this Gallium driver and compare verdicts
  std::string shard;             // --shard K/N as given ("" = from the environment, or none)
};

// Adds PATH..., --jobs, --timeout, --vertex, --fragment, --json, --junit, -q.
void add_batch_options(CLI::App& app, BatchCli& cli);

// Runs the batch with progress lines and the summary on stdout, writes the
// reports, and returns the exit status (README "Exit status").
int run_batch_cli(BatchCli& cli, const char* command);

// Parses with CLI11; on --help or a usage error prints and returns true with `status` set.
bool parse_or_exit(CLI::App& app, int argc, char** argv, int& status);

}  // namespace sc
