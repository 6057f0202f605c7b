#include <sstream>

#include "cli/commands.h"

namespace sc {

const CommandInfo kCommands[] = {
    {"run", "render cases and compare them with their golden images", true},
    {"bless", "write golden images where they are missing or differ", true},
    {"render", "render one case to an image file", true},
    {"grade", "grade a class's submissions: gradebook, per-student reports, class summary", true},
    {"verify-golden", "check golden images against an independent CPU reference", true},
    {"mutate", "mutation score of a case suite: mutants of its reference shaders", true},
    {"sweep", "speed against accuracy over image sizes and comparators", true},
    {"lint", "check GLSL shaders with glslang and lighting-aware rules", false},
};
const int kCommandCount = sizeof(kCommands) / sizeof(kCommands[0]);

const CommandInfo* find_command(const std::string& name) {
  for (int i = 0; i < kCommandCount; ++i)
    if (name == kCommands[i].name) return &kCommands[i];
  return nullptr;
}

std::string top_level_help(const char* program) {
  std::ostringstream os;
  os << "shadercheck: a GLSL shader test harness and linter\n\n"
     << "usage: " << program << " COMMAND [OPTIONS] [ARGS...]\n"
     << "       " << program << " COMMAND --help\n\ncommands:\n";
  for (int i = 0; i < kCommandCount; ++i) {
    std::string name = kCommands[i].name;
    os << "  " << name << std::string(name.size() < 14 ? 14 - name.size() : 1, ' ') << kCommands[i].summary << "\n";
  }
  os << "\nexit status:\n"
     << "  0  every case passed (lint: nothing at or above --fail-on)\n"
     << "  1  some case did not pass (lint: findings at or above --fail-on)\n"
     << "  2  usage error, invalid case file or set-up problem\n";
  return os.str();
}

}  // namespace sc
