// `shadercheck`: the thin front end. Lint runs here; commands that render are
// handed to `shadercheck-engine` by exec, keeping this binary's start-up free of
// OpenImageIO and GL.
#include <unistd.h>

#include <climits>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/exit_status.h"

namespace {

std::string engine_path() {
  if (const char* env = std::getenv("SHADERCHECK_ENGINE")) return env;
  char buf[PATH_MAX];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "shadercheck-engine";
  buf[n] = '\0';
  std::string self(buf);
  return self.substr(0, self.rfind('/') + 1) + "shadercheck-engine";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sc;
  if (argc < 2) {
    std::cerr << top_level_help("shadercheck");
    return to_int(ExitStatus::usage);
  }
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    std::cout << top_level_help("shadercheck");
    return to_int(ExitStatus::ok);
  }
  if (name == "--version") {
    std::cout << "shadercheck 0.1.0\n";
    return to_int(ExitStatus::ok);
  }
  const CommandInfo* cmd = find_command(name);
  if (!cmd) {
    std::cerr << "shadercheck: error: unknown command '" << name << "'\n\n" << top_level_help("shadercheck");
    return to_int(ExitStatus::usage);
  }
  if (!cmd->in_engine) return cmd_lint(argc - 1, argv + 1);

  std::string engine = engine_path();
  std::vector<char*> args;
  args.push_back(const_cast<char*>(engine.c_str()));
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(engine.c_str(), args.data());
  std::cerr << "shadercheck: error: cannot start " << engine << ": " << std::strerror(errno) << "\n";
  return to_int(ExitStatus::usage);
}
