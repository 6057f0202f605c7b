// SIGINT/SIGTERM as a value the run layer can poll, instead of death mid-batch.
// While an InterruptScope is alive the signals set a flag and wake a pipe that
// the worker pool polls beside its workers; the command then writes its reports
// for what finished and exits 130 (ExitStatus::interrupted), as ninja does.
#pragma once

namespace sc {

class InterruptScope {
 public:
  InterruptScope();   // installs the handlers (nested scopes share the outer one)
  ~InterruptScope();  // restores what was there before
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  bool owner_ = false;
};

// The signal that arrived inside the current scope, 0 if none (or no scope).
int interrupt_signal();
// Becomes readable when a signal arrives; -1 outside a scope. For poll().
int interrupt_fd();
// "SIGINT", "SIGTERM", ...
const char* signal_name(int sig);

}  // namespace sc
