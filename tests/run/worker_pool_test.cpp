// Isolation: hangs become timeouts, crashes become crashes, the batch goes on,
// workers are reused between jobs and none outlives the pool.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <map>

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

TEST(WorkerPool, MoreWorkersThanJobsIsFine) {
  Outcome o = run(1, 8, 5, ok_result);
  ASSERT_EQ(o.results.size(), 1u);
  EXPECT_EQ(o.results[0].verdict, Verdict::pass);
}

}  // namespace
}  // namespace sc
