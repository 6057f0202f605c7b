// The process exit statuses of every subcommand, in one place (README "Exit status";
// `shadercheck --help` prints kExitStatuses).
#pragma once

namespace sc {

enum class ExitStatus : int {
  ok = 0,            // every case passed / nothing at or above --fail-on was found
  failed = 1,        // some case did not pass / lint findings at or above --fail-on
  usage = 2,         // bad command line, unreadable or invalid case file, set-up error
  interrupted = 130, // stopped by SIGINT/SIGTERM; reports hold what finished (as ninja: 128 + SIGINT)
};

inline int to_int(ExitStatus s) { return static_cast<int>(s); }

struct ExitStatusInfo {
  ExitStatus status;
  const char* meaning;
};

inline constexpr ExitStatusInfo kExitStatuses[] = {
    {ExitStatus::ok, "every case passed (lint: nothing at or above --fail-on)"},
    {ExitStatus::failed, "some case did not pass (lint: findings at or above --fail-on)"},
    {ExitStatus::usage, "usage error, invalid case file, or a case that could not be checked (verdict error)"},
    {ExitStatus::interrupted, "interrupted (SIGINT/SIGTERM): reports were written for what finished"},
};

// The more serious of two statuses: interrupted > usage > failed > ok.
inline ExitStatus worse(ExitStatus a, ExitStatus b) {
  auto rank = [](ExitStatus s) {
    switch (s) {
      case ExitStatus::ok: return 0;
      case ExitStatus::failed: return 1;
      case ExitStatus::usage: return 2;
      case ExitStatus::interrupted: return 3;
    }
    return 0;
  };
  return rank(a) >= rank(b) ? a : b;
}

}  // namespace sc
