// `shadercheck-engine`: the commands that render (kCommands entries with
// in_engine = true). Started by `shadercheck` with the same arguments; usable
// directly too.
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "core/exit_status.h"

namespace {

struct EngineHandler {
  const char* name;
  sc::CommandHandler handler;
};

// One line per rendering command; the names match kCommands.
const EngineHandler kHandlers[] = {
    {"run", sc::cmd_run},
    {"bless", sc::cmd_bless},
    {"render", sc::cmd_render},
    {"grade", sc::cmd_grade},
    {"verify-golden", sc::cmd_verify_golden},
    {"mutate", sc::cmd_mutate},
    {"sweep", sc::cmd_sweep},
};

}  // namespace

int main(int argc, char** argv) {
  using namespace sc;
  if (argc < 2) {
    std::cerr << top_level_help("shadercheck");
    return to_int(ExitStatus::usage);
  }
  std::string name = argv[1];
  for (const EngineHandler& h : kHandlers)
    if (name == h.name) return h.handler(argc - 1, argv + 1);
  std::cerr << "shadercheck-engine: error: '" << name << "' is not a rendering command\n\n"
            << top_level_help("shadercheck");
  return to_int(ExitStatus::usage);
}
