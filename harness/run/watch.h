// `run --watch`: check every case once, then keep the workers (their GL
// contexts, compiled programs and decoded goldens) and re-check, on each save,
// only the cases that use a changed file: a case file, a shader it draws (or a
// --vertex/--fragment override) or a golden it names. Files are watched with
// inotify on their folders, so editors that save by writing a new file and
// renaming it over the old one are seen too.
//
// The workers were forked before the edits, so a job carries what it is about
// (the case file's path and its --out stem, WorkerPool's payload) and the worker
// reads the case, its shaders and its goldens afresh; the parent reloads the
// case files itself only to know what each case depends on. A shader that hangs
// or crashes the driver costs its worker (timeout / crash, as in a batch); the
// next re-check forks a fresh one.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "run/batch.h"

namespace sc {

struct WatchOptions {
  BatchOptions batch;        // paths, overrides, run options, pool, worker set-up, lint
  double settle_ms = 2;      // after the first event, wait this long for the rest of a save
  // Tests and benchmarks: stop after this many re-checks (0: until SIGINT/SIGTERM).
  int max_rounds = 0;
};

struct WatchRound {
  bool initial = false;          // the first check of every case
  std::vector<std::string> changed_files;  // what triggered it
  size_t checked = 0;            // cases re-checked
  size_t changed = 0;            // of them, those whose verdict or message changed
  size_t removed = 0;            // case files that disappeared
  double ms = 0;                 // from the first event read to the last result
  std::vector<CaseResult> all;   // every case's latest result, in file order
};

struct WatchCallbacks {
  // A case checked in this round whose outcome differs from the last one (null
  // `before` for a new case, and for every case in the initial round).
  // `index` counts the cases reported in this round, of `total` checked.
  std::function<void(const CaseResult& now, const CaseResult* before, int index, int total)> changed;
  std::function<void(const CaseResult& last)> removed;
  std::function<void(const WatchRound&)> round;
  std::function<void(const std::string&)> note;   // "watching ...", problems with the watch itself
};

// Runs until interrupted (or max_rounds). Returns the exit status of the last
// state (ExitStatus::interrupted when stopped by a signal), usage for a watch
// that cannot start.
int watch_cases(const WatchOptions& options, const WatchCallbacks& callbacks);

}  // namespace sc
