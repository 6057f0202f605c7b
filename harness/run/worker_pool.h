// Runs jobs in worker processes forked from this one after every library is
// loaded (fork, not exec: a fresh process pays ~170 ms to load OpenImageIO).
// A worker serves many jobs and keeps its state (GL context, compiled programs,
// decoded goldens) between them. The parent enforces a wall-clock limit per job:
// a worker that overruns it is killed (timeout), one that dies is reported
// (crash), and either way a fresh worker takes over the remaining jobs.
// Workers die with the parent (PR_SET_PDEATHSIG), so none is ever left behind.
//
// The parent must not have created a GL context or any thread-pool work before
// calling run_pool: only the memory image is inherited, not threads.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "report/case_result.h"

namespace sc {

struct PoolOptions {
  int jobs = 1;                 // worker processes
  double timeout_s = 10;        // per job, measured from dispatch
  long memory_limit_mb = 0;     // RLIMIT_AS per worker; 0 = none
};

// Runs in a worker. Must not throw; whatever it returns is sent to the parent.
using JobFn = std::function<CaseResult(size_t index)>;
// Runs in the parent: what to report for a job whose worker timed out or died
// (name and file filled in; the pool sets verdict, message and time).
using SkeletonFn = std::function<CaseResult(size_t index)>;
// Runs in the parent as each job finishes, in completion order.
using DoneFn = std::function<void(size_t index, CaseResult&& result)>;

void run_pool(size_t count, const PoolOptions& options, const JobFn& job, const SkeletonFn& skeleton,
              const DoneFn& done);

}  // namespace sc
