#include "run/interrupt.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <string>

namespace sc {
namespace {

volatile sig_atomic_t g_signal = 0;
int g_pipe[2] = {-1, -1};
int g_depth = 0;
struct sigaction g_old_int {}, g_old_term {};

void on_signal(int sig) {
  if (g_signal == 0) g_signal = sig;
  int saved = errno;
  char c = 1;
  if (g_pipe[1] >= 0) (void)!::write(g_pipe[1], &c, 1);
  errno = saved;
}

}  // namespace

InterruptScope::InterruptScope() {
  if (g_depth++ > 0) return;
  owner_ = true;
  g_signal = 0;
  if (::pipe2(g_pipe, O_CLOEXEC | O_NONBLOCK) != 0) g_pipe[0] = g_pipe[1] = -1;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &g_old_int);
  ::sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptScope::~InterruptScope() {
  --g_depth;
  if (!owner_) return;
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
  for (int& fd : g_pipe) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
}

int interrupt_signal() { return g_depth > 0 ? static_cast<int>(g_signal) : 0; }
int interrupt_fd() { return g_depth > 0 ? g_pipe[0] : -1; }

const char* signal_name(int sig) {
  static thread_local std::string name;
  const char* abbrev = sigabbrev_np(sig);
  name = abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
  return name.c_str();
}

}  // namespace sc
