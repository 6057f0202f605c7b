// Progress while grading: on a terminal one line redrawn in place (a bar, counts
// and an ETA); otherwise one plain line per finished job, which logs and CI
// consoles keep readable.
#pragma once
#include <chrono>
#include <ostream>
#include <string>

namespace sc::grade {

class Progress {
 public:
  Progress(std::ostream& os, bool terminal, int total, int already_done, bool quiet);
  void job_done(const std::string& student, const std::string& item, const std::string& verdict);
  void finish();

 private:
  void draw(const std::string& last);
  std::ostream& os_;
  bool terminal_, quiet_;
  int total_, done_, resumed_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace sc::grade
