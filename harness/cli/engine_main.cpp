// `shadercheck-engine`: the commands that render (run, bless, render). Started by
// `shadercheck` with the same arguments; usable directly too.
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "core/exit_status.h"

int main(int argc, char** argv) {
  using namespace sc;
  if (argc < 2) {
    std::cerr << top_level_help("shadercheck");
    return to_int(ExitStatus::usage);
  }
  std::string name = argv[1];
  const CommandInfo* cmd = find_command(name);
  if (!cmd || !cmd->in_engine) {
    std::cerr << "shadercheck-engine: error: '" << name << "' is not a rendering command\n\n"
              << top_level_help("shadercheck");
    return to_int(ExitStatus::usage);
  }
  if (name == "run") return cmd_run(argc - 1, argv + 1);
  if (name == "bless") return cmd_bless(argc - 1, argv + 1);
  return cmd_render(argc - 1, argv + 1);
}
