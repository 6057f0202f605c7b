#include "core/progress.h"

#include <cstdio>

namespace sc {

Progress::Progress(std::ostream& os, Mode mode, int total, int already_done)
    : os_(os), mode_(mode), total_(total), done_(already_done), resumed_(already_done),
      start_(std::chrono::steady_clock::now()) {
  if (mode_ == Mode::bar) draw("");
}

void Progress::set_total(int total) { total_ = total; }

void Progress::draw(const std::string& last) {
  using namespace std::chrono;
  auto now = steady_clock::now();
  double elapsed = duration<double>(now - start_).count();
  int ran = done_ - resumed_;
  char eta[32] = "--:--";
  if (ran > 0 && done_ < total_) {
    int s = static_cast<int>(elapsed / ran * (total_ - done_) + 0.5);
    std::snprintf(eta, sizeof(eta), "%d:%02d", s / 60, s % 60);
  } else if (done_ >= total_) {
    std::snprintf(eta, sizeof(eta), "0:00");
  }
  const int width = 30;
  int filled = total_ > 0 ? (done_ > total_ ? total_ : done_) * width / total_ : width;
  std::string bar(static_cast<size_t>(filled), '#');
  bar += std::string(static_cast<size_t>(width - filled), '-');
  std::string tail = last.size() > 40 ? last.substr(0, 37) + "..." : last;
  char line[256];
  std::snprintf(line, sizeof(line), "\r[%s] %d/%d  ETA %s  %s\x1b[K", bar.c_str(), done_, total_, eta, tail.c_str());
  os_ << line << std::flush;
  last_draw_ = now;
}

void Progress::step(const std::string& item, const std::string& verdict) {
  ++done_;
  switch (mode_) {
    case Mode::off: return;
    case Mode::bar:
      // Redrawing more than ~20 times a second only costs time.
      if (std::chrono::steady_clock::now() - last_draw_ > std::chrono::milliseconds(50) || done_ == total_)
        draw(item);
      return;
    case Mode::lines:
      os_ << (verdict.empty() ? "done" : verdict) << ": " << item << " (" << done_ << " of " << total_ << ")\n";
      return;
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (mode_ == Mode::bar) {
    draw("");
    os_ << "\n";
  }
  os_.flush();
}

}  // namespace sc
