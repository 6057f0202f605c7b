// `shadercheck-engine`: runs the commands whose handlers it links (every
// Binary::engine row of kCommands). Started by `shadercheck` with the same
// arguments; usable directly too.
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "core/exit_status.h"
#include "render/gl_context.h"

int main(int argc, char** argv) {
  using namespace sc;
  if (argc < 2) {
    std::cerr << top_level_help("shadercheck");
    return to_int(ExitStatus::usage);
  }
  const CommandInfo* cmd = find_command(argv[1]);
  if (cmd && cmd->binary == Binary::engine && cmd->handler) {
    // Before any worker is forked: each then finds libOSMesa/libEGL mapped, as when
    // the engine linked OSMesa, instead of loading them itself.
    preload_gl_libraries();
    return cmd->handler(argc - 1, argv + 1);
  }
  std::cerr << "shadercheck-engine: error: '" << argv[1] << "' is not a rendering command\n\n"
            << top_level_help("shadercheck");
  return to_int(ExitStatus::usage);
}
