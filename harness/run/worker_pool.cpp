#include "run/worker_pool.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <vector>

#include "report/result_json.h"

namespace sc {
namespace {

using Clock = std::chrono::steady_clock;

bool write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* data, size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}

// The worker's loop: read a job index, run it, send the result as length-prefixed JSON.
[[noreturn]] void worker_main(int in_fd, int out_fd, const JobFn& job) {
  for (;;) {
    uint64_t index = 0;
    if (!read_all(in_fd, &index, sizeof(index))) break;  // parent closed the pipe: done
    CaseResult r = job(static_cast<size_t>(index));
    std::string msg = case_result_to_json(r);
    uint64_t len = msg.size();
    if (!write_all(out_fd, &len, sizeof(len)) || !write_all(out_fd, msg.data(), msg.size())) break;
  }
  // _exit: no static destructors or atexit handlers of the parent's libraries.
  ::_exit(0);
}

struct Worker {
  pid_t pid = -1;
  int to_child = -1;    // job indices
  int from_child = -1;  // results
  bool busy = false;
  size_t job = 0;
  Clock::time_point started;
};

Worker spawn(const JobFn& job, const PoolOptions& opt, const std::vector<Worker>& others) {
  int down[2], up[2];
  Worker w;
  if (::pipe2(down, O_CLOEXEC) != 0) return w;
  if (::pipe2(up, O_CLOEXEC) != 0) {
    ::close(down[0]);
    ::close(down[1]);
    return w;
  }
  std::fflush(nullptr);  // do not let the child flush the parent's buffered output twice
  pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    ::signal(SIGPIPE, SIG_DFL);
    ::close(down[1]);
    ::close(up[0]);
    for (const Worker& o : others) {  // siblings' pipes: not ours to hold open
      if (o.to_child >= 0) ::close(o.to_child);
      if (o.from_child >= 0) ::close(o.from_child);
    }
    if (opt.memory_limit_mb > 0) {
      rlimit lim{static_cast<rlim_t>(opt.memory_limit_mb) << 20, static_cast<rlim_t>(opt.memory_limit_mb) << 20};
      ::setrlimit(RLIMIT_AS, &lim);
    }
    worker_main(down[0], up[1], job);
  }
  ::close(down[0]);
  ::close(up[1]);
  if (pid < 0) {
    ::close(down[1]);
    ::close(up[0]);
    return w;
  }
  w.pid = pid;
  w.to_child = down[1];
  w.from_child = up[0];
  return w;
}

void retire(Worker& w, bool kill_it) {
  if (w.to_child >= 0) ::close(w.to_child);
  if (w.from_child >= 0) ::close(w.from_child);
  w.to_child = w.from_child = -1;
  if (w.pid > 0) {
    if (kill_it) ::kill(w.pid, SIGKILL);
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  w.pid = -1;
  w.busy = false;
}

// Reaps a worker that closed its pipe and says why it died.
std::string death_reason(Worker& w) {
  int status = 0;
  pid_t pid = w.pid;
  if (w.to_child >= 0) ::close(w.to_child);
  if (w.from_child >= 0) ::close(w.from_child);
  w.to_child = w.from_child = -1;
  w.pid = -1;
  w.busy = false;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    const char* name = sigabbrev_np(sig);
    return std::string("the worker was killed by signal ") + (name ? std::string("SIG") + name : std::to_string(sig)) +
           " (" + strsignal(sig) + ")";
  }
  if (WIFEXITED(status)) return "the worker exited with status " + std::to_string(WEXITSTATUS(status));
  return "the worker stopped unexpectedly";
}

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

void run_pool(size_t count, const PoolOptions& options, const JobFn& job, const SkeletonFn& skeleton,
              const DoneFn& done) {
  if (count == 0) return;
  // A worker that dies must not take the parent with it through a write to its pipe.
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old);

  const int n_workers = static_cast<int>(std::max<size_t>(1, std::min<size_t>(count, std::max(1, options.jobs))));
  std::deque<size_t> pending;
  for (size_t i = 0; i < count; ++i) pending.push_back(i);
  std::vector<Worker> workers(n_workers);
  const auto limit = std::chrono::duration<double>(options.timeout_s);
  size_t finished = 0;

  auto fail_job = [&](Worker& w, Verdict v, const std::string& message) {
    CaseResult r = skeleton(w.job);
    r.verdict = v;
    r.message = message;
    r.time_ms = ms_between(w.started, Clock::now());
    size_t idx = w.job;
    ++finished;
    done(idx, std::move(r));
  };

  while (finished < count) {
    // Hand out work, starting workers as they are needed.
    for (Worker& w : workers) {
      if (pending.empty()) break;
      if (w.busy) continue;
      if (w.pid < 0) {
        w = spawn(job, options, workers);
        if (w.pid < 0) {
          // Could not fork: report the job instead of spinning.
          Worker ghost;
          ghost.job = pending.front();
          ghost.started = Clock::now();
          pending.pop_front();
          fail_job(ghost, Verdict::error, std::string("cannot start a worker process: ") + std::strerror(errno));
          continue;
        }
      }
      w.job = pending.front();
      pending.pop_front();
      uint64_t index = w.job;
      w.started = Clock::now();
      w.busy = true;
      if (!write_all(w.to_child, &index, sizeof(index))) fail_job(w, Verdict::crash, death_reason(w));
    }

    std::vector<pollfd> fds;
    std::vector<Worker*> owners;
    auto now = Clock::now();
    int wait_ms = -1;
    for (Worker& w : workers) {
      if (!w.busy) continue;
      fds.push_back(pollfd{w.from_child, POLLIN, 0});
      owners.push_back(&w);
      double left = std::chrono::duration<double, std::milli>(limit).count() - ms_between(w.started, now);
      int ms = left <= 0 ? 0 : static_cast<int>(left) + 1;
      wait_ms = wait_ms < 0 ? ms : std::min(wait_ms, ms);
    }
    if (fds.empty()) continue;
    int rc = ::poll(fds.data(), fds.size(), wait_ms);
    if (rc < 0 && errno != EINTR) break;
    now = Clock::now();
    for (size_t i = 0; i < fds.size(); ++i) {
      Worker& w = *owners[i];
      if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) {
        uint64_t len = 0;
        std::string msg;
        bool ok = read_all(w.from_child, &len, sizeof(len)) && len < (1u << 30);
        if (ok) {
          msg.resize(len);
          ok = read_all(w.from_child, msg.data(), len);
        }
        CaseResult r;
        std::string why;
        if (ok && case_result_from_json(msg, r, why)) {
          r.time_ms = ms_between(w.started, now);
          w.busy = false;
          size_t idx = w.job;
          ++finished;
          done(idx, std::move(r));
        } else if (ok) {
          fail_job(w, Verdict::crash, "the worker sent an unreadable result: " + why);
          retire(w, true);
        } else {
          std::string reason = death_reason(w);
          fail_job(w, Verdict::crash, reason);
        }
      } else if (ms_between(w.started, now) >= std::chrono::duration<double, std::milli>(limit).count()) {
        retire(w, true);
        char buf[96];
        std::snprintf(buf, sizeof(buf), "the case did not finish within the %.1f s time limit (--timeout)",
                      options.timeout_s);
        fail_job(w, Verdict::timeout, buf);
      }
    }
  }
  for (Worker& w : workers)
    if (w.pid > 0) retire(w, false);  // closing its pipe ends the worker's loop
  ::sigaction(SIGPIPE, &old, nullptr);
}

}  // namespace sc
