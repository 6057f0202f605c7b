// `shadercheck`: the thin front end. Commands whose handler this executable
// links (lint) run here; the others are handed to `shadercheck-engine` by exec,
// keeping this binary's start-up free of OpenImageIO and GL.
#include <unistd.h>

#include <cerrno>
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
  std::vector<char*> args(argv, argv + argc);
  std::string name = args[1];
  if (name == "--help" || name == "-h" || (name == "help" && argc == 2)) {
    std::cout << top_level_help("shadercheck");
    return to_int(ExitStatus::ok);
  }
  if (name == "--version" || name == "-V") {
    std::cout << "shadercheck " << kVersion << "\n";
    return to_int(ExitStatus::ok);
  }
  if (name == "help" && argc == 3 && std::string(args[2]) == "verdicts") {
    std::cout << verdicts_markdown();
    return to_int(ExitStatus::ok);
  }
  if (name == "help" && argc == 3 && std::string(args[2]) == "exit-status") {
    std::cout << exit_status_markdown();
    return to_int(ExitStatus::ok);
  }
  // `help CMD` is `CMD --help`.
  static char help_flag[] = "--help";
  if (name == "help") {
    args.erase(args.begin() + 1);
    args.resize(3);
    args[2] = help_flag;
    name = args[1];
  }
  const CommandInfo* cmd = find_command(name);
  if (!cmd) {
    std::string hint = closest_command(name);
    std::cerr << "shadercheck: error: unknown command '" << name << "'"
              << (hint.empty() ? "" : "; did you mean '" + hint + "'?") << "\n\n"
              << top_level_help("shadercheck");
    return to_int(ExitStatus::usage);
  }
  if (cmd->handler) return cmd->handler(static_cast<int>(args.size()) - 1, args.data() + 1);

  std::string engine = engine_path();
  args[0] = const_cast<char*>(engine.c_str());
  args.push_back(nullptr);
  ::execv(engine.c_str(), args.data());
  std::cerr << "shadercheck: error: cannot start " << engine << ": " << std::strerror(errno) << "\n";
  return to_int(ExitStatus::usage);
}
