// The subcommands, in one table. Each is handled by one of the two executables:
// `shadercheck` runs the ones that need no image or GL library (lint) itself and
// execs `shadercheck-engine` (beside it) for the rest, so that lint-on-save never
// pays for loading OpenImageIO (~170 ms per process, docs/BENCHMARKS.md).
#pragma once
#include <string>

namespace sc {

using CommandHandler = int (*)(int argc, char** argv);  // argv[0] is the command name

struct CommandInfo {
  const char* name;
  const char* summary;
  bool in_engine;  // handled by shadercheck-engine
};

extern const CommandInfo kCommands[];
extern const int kCommandCount;

const CommandInfo* find_command(const std::string& name);
std::string top_level_help(const char* program);

// Handlers, one per command, each in cli/cmd_<name>.cpp.
int cmd_lint(int argc, char** argv);
int cmd_run(int argc, char** argv);
int cmd_bless(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_grade(int argc, char** argv);
int cmd_verify_golden(int argc, char** argv);
int cmd_mutate(int argc, char** argv);
int cmd_sweep(int argc, char** argv);

}  // namespace sc
