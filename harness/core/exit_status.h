// The process exit statuses of every subcommand, in one place (README "Exit status").
#pragma once

namespace sc {

enum class ExitStatus : int {
  ok = 0,          // every case passed / nothing at or above --fail-on was found
  failed = 1,      // some case did not pass / lint findings at or above --fail-on
  usage = 2,       // bad command line, unreadable or invalid case file, set-up error
};

inline int to_int(ExitStatus s) { return static_cast<int>(s); }

}  // namespace sc
