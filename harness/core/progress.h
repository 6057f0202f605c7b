// Progress of a long command, one style for every command (grade, mutate, sweep,
// verify-golden): on a terminal one line redrawn in place (a bar, counts, an ETA
// and the last item); otherwise, where the command asks for it, one plain line per
// finished job, which logs and CI consoles keep readable; or nothing (piped, -q).
#pragma once
#include <chrono>
#include <ostream>
#include <string>

namespace sc {

class Progress {
 public:
  enum class Mode { off, lines, bar };
  // The bar on a terminal, `when_piped` elsewhere, nothing with -q.
  static Mode choose(bool terminal, bool quiet, Mode when_piped = Mode::off) {
    return quiet ? Mode::off : terminal ? Mode::bar : when_piped;
  }

  // `already_done` jobs count as done from the start (a resumed run) but not in the ETA.
  Progress(std::ostream& os, Mode mode, int total, int already_done = 0);
  // One more job finished: `item` names it, `verdict` (lines mode) says how it went.
  void step(const std::string& item, const std::string& verdict = "");
  // Jobs are counted as they are known (a command that plans in stages).
  void set_total(int total);
  // Ends the bar's line; call once after the last step.
  void finish();
  Mode mode() const { return mode_; }

 private:
  void draw(const std::string& last);
  std::ostream& os_;
  Mode mode_;
  int total_, done_, resumed_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace sc
