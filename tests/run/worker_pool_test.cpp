// Isolation: hangs become timeouts, crashes become crashes, the batch goes on,
// workers are reused between jobs and none outlives the pool.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "run/worker_pool.h"

namespace sc {
namespace {

struct Outcome {
  std::map<size_t, CaseResult> results;
};

Outcome run(size_t n, int jobs, double timeout, const JobFn& job) {
  Outcome o;
  PoolOptions opt;
  opt.jobs = jobs;
  opt.timeout_s = timeout;
  run_pool(
      n, opt, job,
      [](size_t i) {
        CaseResult r;
        r.name = "job" + std::to_string(i);
        return r;
      },
      [&](size_t i, CaseResult&& r) {
        EXPECT_EQ(o.results.count(i), 0u) << "job " << i << " reported twice";
        o.results[i] = std::move(r);
      });
  return o;
}

CaseResult ok_result(size_t i) {
  CaseResult r;
  r.name = "job" + std::to_string(i);
  r.verdict = Verdict::pass;
  r.message = std::to_string(::getpid());
  return r;
}

bool no_children_left() {
  int status;
  return ::waitpid(-1, &status, WNOHANG) == -1 && errno == ECHILD;
}

TEST(WorkerPool, RunsEveryJobOnceAndReusesWorkers) {
  Outcome o = run(6, 1, 5, ok_result);
  ASSERT_EQ(o.results.size(), 6u);
  for (auto& [i, r] : o.results) {
    EXPECT_EQ(r.verdict, Verdict::pass);
    EXPECT_EQ(r.message, o.results[0].message) << "one worker should serve every job";
    EXPECT_NE(r.message, std::to_string(::getpid())) << "jobs must run in a child process";
  }
  EXPECT_TRUE(no_children_left());
}

TEST(WorkerPool, HangBecomesTimeoutWithinLimitPlusOneSecondAndBatchGoesOn) {
  auto t0 = std::chrono::steady_clock::now();
  Outcome o = run(4, 2, 0.5, [](size_t i) {
    if (i == 1) {
      volatile unsigned long x = 0;
      for (;;) x = x + 1;  // a real busy loop, like a shader that never ends
    }
    return ok_result(i);
  });
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(o.results.size(), 4u);
  EXPECT_EQ(o.results[1].verdict, Verdict::timeout);
  EXPECT_EQ(o.results[1].name, "job1");
  EXPECT_GE(o.results[1].time_ms, 500.0);
  EXPECT_LT(o.results[1].time_ms, 1500.0);
  for (size_t i : {0u, 2u, 3u}) EXPECT_EQ(o.results[i].verdict, Verdict::pass) << i;
  EXPECT_LT(s, 1.5);
  EXPECT_TRUE(no_children_left());
}

TEST(WorkerPool, CrashIsReportedWithItsSignalAndAFreshWorkerTakesOver) {
  Outcome o = run(4, 1, 5, [](size_t i) {
    if (i == 1) ::raise(SIGSEGV);
    if (i == 2) ::abort();
    return ok_result(i);
  });
  ASSERT_EQ(o.results.size(), 4u);
  EXPECT_EQ(o.results[1].verdict, Verdict::crash);
  EXPECT_NE(o.results[1].message.find("SIGSEGV"), std::string::npos) << o.results[1].message;
  EXPECT_EQ(o.results[2].verdict, Verdict::crash);
  EXPECT_NE(o.results[2].message.find("SIGABRT"), std::string::npos) << o.results[2].message;
  EXPECT_EQ(o.results[0].verdict, Verdict::pass);
  EXPECT_EQ(o.results[3].verdict, Verdict::pass);
  EXPECT_NE(o.results[0].message, o.results[3].message) << "the crashed worker must have been replaced";
  EXPECT_TRUE(no_children_left());
}

TEST(WorkerPool, WorkerThatExitsIsACrash) {
  Outcome o = run(2, 1, 5, [](size_t i) {
    if (i == 0) ::_exit(3);
    return ok_result(i);
  });
  EXPECT_EQ(o.results[0].verdict, Verdict::crash);
  EXPECT_NE(o.results[0].message.find("status 3"), std::string::npos) << o.results[0].message;
  EXPECT_EQ(o.results[1].verdict, Verdict::pass);
}

TEST(WorkerPool, ManyHangsInParallelStillFinishInTime) {
  auto t0 = std::chrono::steady_clock::now();
  Outcome o = run(6, 2, 0.3, [](size_t i) {
    if (i % 2 == 0) ::pause();  // blocked, not spinning: also a timeout
    return ok_result(i);
  });
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& [i, r] : o.results) EXPECT_EQ(r.verdict, i % 2 == 0 ? Verdict::timeout : Verdict::pass) << i;
  EXPECT_LT(s, 3 * 0.3 + 1.0);
  EXPECT_TRUE(no_children_left());
}

// Processes whose parent is this test process, from /proc (no procps needed).
int children_of_this_process() {
  int n = 0;
  const std::string me = std::to_string(::getpid());
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string stat;
    std::getline(in, stat);
    size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    std::string state, ppid;
    rest >> state >> ppid;
    if (ppid == me && state != "Z") ++n;
  }
  return n;
}

int g_polls = 0;
// Fails once only the jobs that never finish are left: the first poll that sees
// nothing for 2 s. (Failing "after two polls" raced: when jobs 0 and 1 were both
// collected by the first poll, the second one waited out the 30 s job limit.)
int poll_fails_after_two(pollfd* fds, nfds_t n, int timeout) {
  ++g_polls;
  int rc = ::poll(fds, n, timeout < 0 || timeout > 2000 ? 2000 : timeout);
  if (rc == 0) {
    errno = EBADF;
    return -1;
  }
  return rc;
}

TEST(WorkerPool, PollFailureReportsEveryUnfinishedJobAndLeavesNoWorker) {
  g_polls = 0;
  PoolOptions opt;
  opt.jobs = 2;
  opt.timeout_s = 30;
  opt.poll_fn = poll_fails_after_two;
  std::map<size_t, CaseResult> got;
  auto t0 = std::chrono::steady_clock::now();
  run_pool(
      10, opt,
      [](size_t i) {
        if (i >= 2) ::pause();  // would never finish on its own
        return ok_result(i);
      },
      [](size_t i) {
        CaseResult r;
        r.name = "job" + std::to_string(i);
        return r;
      },
      [&](size_t i, CaseResult&& r) { got[i] = std::move(r); });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  ASSERT_EQ(got.size(), 10u) << "every job needs a result";
  int errors = 0;
  for (auto& [i, r] : got) {
    if (r.verdict == Verdict::error) {
      ++errors;
      EXPECT_NE(r.message.find("poll"), std::string::npos) << r.message;
    }
  }
  EXPECT_GE(errors, 8);
  EXPECT_EQ(children_of_this_process(), 0);
  EXPECT_TRUE(no_children_left());
}

TEST(WorkerPool, SigtermMidBatchInterruptsTheRestAndKillsTheWorkers) {
  PoolOptions opt;
  opt.jobs = 2;
  opt.timeout_s = 30;
  std::map<size_t, CaseResult> got;
  const pid_t self = ::getpid();
  PoolRun ran = run_pool(
      8, opt,
      [self](size_t i) {
        if (i == 3) {
          ::usleep(200000);  // job 2 has finished by then
          ::kill(self, SIGTERM);  // as `timeout` or Slurm would send it
        }
        if (i >= 3) ::pause();
        return ok_result(i);
      },
      [](size_t i) {
        CaseResult r;
        r.name = "job" + std::to_string(i);
        return r;
      },
      [&](size_t i, CaseResult&& r) { got[i] = std::move(r); });
  EXPECT_TRUE(ran.interrupted);
  EXPECT_EQ(ran.signal, SIGTERM);
  ASSERT_EQ(got.size(), 8u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(got[i].verdict, Verdict::pass) << i;
  for (size_t i = 4; i < 8; ++i) {
    EXPECT_EQ(got[i].verdict, Verdict::interrupted) << i;
    EXPECT_NE(got[i].message.find("SIGTERM"), std::string::npos) << got[i].message;
  }
  EXPECT_EQ(children_of_this_process(), 0);
}

TEST(WorkerPool, KillFromOutsideIsRetriedOnceThenAnInfrastructureError) {
  // Job 0 is killed with SIGKILL by "someone else" once: retried, it passes.
  // Job 1 is killed every time: an infrastructure error, not the job's crash.
  char flag[] = "/tmp/sc_pool_killed_XXXXXX";
  int fd = ::mkstemp(flag);
  ASSERT_GE(fd, 0);
  ::close(fd);
  ::unlink(flag);
  std::string marker = flag;
  Outcome o = run(3, 1, 10, [&](size_t i) {
    if (i == 0 && ::access(marker.c_str(), F_OK) != 0) {
      std::FILE* f = std::fopen(marker.c_str(), "w");
      if (f) std::fclose(f);
      ::kill(::getpid(), SIGKILL);
    }
    if (i == 1) ::kill(::getpid(), SIGKILL);
    return ok_result(i);
  });
  ::unlink(marker.c_str());
  EXPECT_EQ(o.results[0].verdict, Verdict::pass) << o.results[0].message;
  EXPECT_EQ(o.results[1].verdict, Verdict::error);
  EXPECT_NE(o.results[1].message.find("infrastructure"), std::string::npos) << o.results[1].message;
  EXPECT_EQ(o.results[2].verdict, Verdict::pass);
  EXPECT_TRUE(no_children_left());
}

TEST(WorkerPool, AnExceptionFromTheCallbackStillKillsAndReapsTheWorkers) {
  PoolOptions opt;
  opt.jobs = 2;
  opt.timeout_s = 30;
  EXPECT_THROW(run_pool(
                   6, opt,
                   [](size_t i) {
                     if (i > 0) ::pause();
                     return ok_result(i);
                   },
                   [](size_t) { return CaseResult{}; },
                   [](size_t, CaseResult&&) { throw std::runtime_error("report writer failed"); }),
               std::runtime_error);
  EXPECT_EQ(children_of_this_process(), 0);
  EXPECT_TRUE(no_children_left());
}

TEST(WorkerPool, SetupHookRunsOnceInEachWorkerBeforeItsFirstJob) {
  PoolOptions opt;
  opt.jobs = 1;
  static int setups = 0;  // per process: the worker's copy
  opt.worker_setup = [] { ++setups; };
  Outcome o;
  run_pool(
      3, opt,
      [](size_t i) {
        CaseResult r = ok_result(i);
        r.message = std::to_string(setups);
        return r;
      },
      [](size_t) { return CaseResult{}; }, [&](size_t i, CaseResult&& r) { o.results[i] = std::move(r); });
  for (auto& [i, r] : o.results) EXPECT_EQ(r.message, "1") << "job " << i;
  EXPECT_EQ(setups, 0) << "the hook must not run in the parent";
}

TEST(WorkerPool, MoreWorkersThanJobsIsFine) {
  Outcome o = run(1, 8, 5, ok_result);
  ASSERT_EQ(o.results.size(), 1u);
  EXPECT_EQ(o.results[0].verdict, Verdict::pass);
}

}  // namespace
}  // namespace sc
