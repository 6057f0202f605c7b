#include "grade/grade_run.h"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "core/elapsed.h"
#include "core/exit_status.h"
#include "core/progress.h"
#include "core/rule_ids.h"
#include "core/text_util.h"
#include "explain/explain.h"
#include "grade/assignment_loader.h"
#include "grade/grade_job.h"
#include "grade/grade_merge.h"
#include "grade/grade_plan.h"
#include "grade/journal.h"
#include "grade/limits_check.h"
#include "grade/submission.h"
#include "image/image_module.h"
#include "report/grade_report.h"
#include "run/interrupt.h"
#include "run/worker_pool.h"
#include "run/worker_setup.h"

namespace fs = std::filesystem;

namespace sc::grade {
namespace {

bool is_inside(const fs::path& child, const fs::path& parent) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(child, ec), p = fs::weakly_canonical(parent, ec);
  auto [pe, ce] = std::mismatch(p.begin(), p.end(), c.begin(), c.end());
  return pe == p.end();
}

// The output folder's lock, released with the process however it ends.
struct FolderLock {
  int fd = -1;
  ~FolderLock() {
    if (fd >= 0) ::close(fd);
  }
};

// One `shadercheck grade`, as the steps run() takes in order. A step that stops the
// run has printed why and returns false; the run then exits with ExitStatus::usage.
class GradeRun {
 public:
  GradeRun(const GradeOptions& opt, std::ostream& out, std::ostream& err) : opt_(opt), out_(out), err_(err) {}

  int run() {
    if (!load_assignment() || !check_goldens() || !open_output() || !lock_output()) return to_int(ExitStatus::usage);
    remove_stale_temporaries();
    if (!load_class() || !write_shard_manifest()) return to_int(ExitStatus::usage);
    jobs_ = plan_jobs(a_, subs_, reference_, opt_.lint, opt_.jobs);
    if (!open_journal() || !merge_shards() || !plan_todo()) return to_int(ExitStatus::usage);
    start_workers();
    if (!check_limits()) return to_int(ExitStatus::usage);
    PoolRun ran = grade_jobs();
    if (!open_explain_journal()) return to_int(ExitStatus::usage);
    // A merge names no cause itself: the shards did, with the renderer they had.
    if (opt_.explain && !ran.interrupted && opt_.merge_from.empty()) {
      PoolRun explained = explain_failures();
      if (explained.interrupted) ran = explained;
    }
    std::string why;
    if (!explained_.sync(why)) stop(explain_path_, rule_id::kGradeIo, "cannot sync the journal: " + why);
    GradeBook book = gradebook();
    const bool written = write_outputs(book);
    print_summary(book, written);
    if (ran.interrupted) {
      err_ << "shadercheck grade: interrupted by " << signal_name(ran.signal)
           << ": the outputs hold the jobs that finished; run the same command again to grade the rest\n";
      return to_int(ExitStatus::interrupted);
    }
    return to_int(!written || journal_failed_ ? ExitStatus::usage : ExitStatus::ok);
  }

 private:
  // Prints an error about `path`; false, for a step to return.
  bool one() const { return opt_.platform != Platform::none; }  // one submission, in a platform's layout

  bool stop(const std::string& path, const std::string& rule, const std::string& message) {
    err_ << format(make_error(path, 0, 0, rule, message)) << "\n";
    return false;
  }

  bool load_assignment() {
    t0_ = Clock::now();
    AssignmentLoad load = load_assignment_file(opt_.assignment);
    for (const Diagnostic& d : load.diagnostics) err_ << format(d) << "\n";
    if (!load.ok) return false;
    a_ = std::move(load.assignment);
    Diagnostics chosen = select_exercises(a_, opt_.exercises, opt_.data_file);
    for (const Diagnostic& d : chosen) err_ << format(d) << "\n";
    if (!chosen.empty()) return false;
    if (opt_.reference) a_.expected = Assignment::Expected::reference;
    reference_ = a_.expected == Assignment::Expected::reference;
    timeout_ = opt_.timeout_s > 0 ? opt_.timeout_s : a_.timeout_s;
    memory_ = opt_.memory_limit_mb >= 0 ? opt_.memory_limit_mb
                                        : (a_.memory_limit_mb > 0 ? a_.memory_limit_mb : kDefaultMemoryLimitMb);
    return true;
  }

  // A missing golden is the instructor's problem: say so once, before grading anyone.
  bool check_goldens() {
    if (reference_) return true;
    bool missing = false;
    for (const Exercise& e : a_.exercises)
      for (const GradedCase& c : e.cases) {
        std::vector<std::pair<std::string, SourcePos>> all{{c.spec.golden, c.spec.golden_pos}};
        for (const AlternateGolden& alt : c.spec.alternates) all.push_back({alt.path, alt.pos});
        for (const auto& [path, pos] : all) {
          std::error_code ec;
          if (!path.empty() && fs::is_regular_file(path, ec)) continue;
          err_ << format(make_error(c.spec.file, pos.line, pos.column, rule_id::kCaseMissingFile,
                                    "golden image not found: " + path +
                                        " (bless it, or grade with expected: reference)"))
               << "\n";
          missing = true;
        }
      }
    return !missing;
  }

  bool open_output() {
    std::string out_dir = opt_.out;
    if (out_dir.empty() && one())
      out_dir = (fs::path(opt_.results_file).parent_path() / "shadercheck").string();
    if (out_dir.empty()) {
      err_ << "shadercheck grade: error: --out DIR is required\n";
      return false;
    }
    sub_root_ = one() ? opt_.submission_dir : opt_.submissions;
    std::error_code ec;
    if (!fs::is_directory(sub_root_, ec)) return stop(sub_root_, rule_id::kUsage, "the submissions folder does not exist");
    if (is_inside(out_dir, sub_root_))
      return stop(out_dir, rule_id::kUsage,
                  "the output folder is inside the submissions folder: it would be graded as a student");
    fs::create_directories(out_dir, ec);
    if (ec) return stop(out_dir, rule_id::kUsage, "cannot create the output folder: " + ec.message());
    outp_ = fs::path(out_dir);
    work_dir_ = (outp_ / ".work").string();
    return true;
  }

  // One grader per output folder: two runs appending to one journal tore its
  // lines and lost jobs. The lock goes with the process, however it ends. It is a
  // POSIX record lock, not flock(): forked workers do not inherit it, so a grader
  // killed with SIGKILL frees the folder at once, not when its last worker has died
  // (grade.resume re-ran into "another grade is writing" on a loaded machine).
  bool lock_output() {
    const std::string lock_path = (outp_ / ".lock").string();
    lock_.fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    struct flock whole {};
    whole.l_type = F_WRLCK;
    whole.l_whence = SEEK_SET;
    if (lock_.fd >= 0 && ::fcntl(lock_.fd, F_SETLK, &whole) == 0) return true;
    return stop(outp_.string(), rule_id::kUsage,
                lock_.fd < 0 ? "cannot lock the output folder: " + std::string(std::strerror(errno))
                             : "another `shadercheck grade` is writing to this output folder; wait "
                               "for it to finish or use another --out");
  }

  // Image temporaries (NAME.png.tmpPID.png) that a worker killed mid-write left behind
  // in an earlier, interrupted run: the resumed outputs are the uninterrupted run's.
  // Safe under the lock: no other grader writes here.
  void remove_stale_temporaries() {
    std::error_code ec;
    for (const fs::path& sub : {outp_ / "expected", outp_ / "students"}) {
      if (!fs::is_directory(sub, ec)) continue;
      std::vector<fs::path> stale;
      for (fs::recursive_directory_iterator it(sub, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const size_t at = name.rfind(".tmp");
        const bool after_image = at != std::string::npos && at >= 4 &&
                                 (name.compare(at - 4, 4, ".png") == 0 || name.compare(at - 4, 4, ".exr") == 0);
        if (!after_image || !it->is_regular_file(ec)) continue;
        size_t k = at + 4;
        while (k < name.size() && std::isdigit(static_cast<unsigned char>(name[k]))) ++k;
        if (k > at + 4 && (name.compare(k, std::string::npos, ".png") == 0 || name.compare(k, std::string::npos, ".exr") == 0))
          stale.push_back(it->path());
      }
      for (const fs::path& p : stale) fs::remove(p, ec);
    }
  }

  bool load_class() {
    Diagnostics problems;
    sharded_ = opt_.shard.active() && !one();
    if (one()) subs_.push_back(load_submission(sub_root_, "submission", "submission", a_, work_dir_));
    else if (sharded_)
      subs_ = load_submissions(sub_root_, a_, work_dir_, problems,
                               [&](const std::string& name) { return shard_owns(opt_.shard, name); });
    else subs_ = load_submissions(sub_root_, a_, work_dir_, problems);
    for (const Diagnostic& d : problems) err_ << format(d) << "\n";
    if (has_errors(problems)) return false;
    if (subs_.empty() && !sharded_)
      return stop(sub_root_, rule_id::kUsage, "no submissions found (one folder or .zip per student)");
    return true;
  }

  // What this shard graded, for `shadercheck merge --grades` (absolute paths: the
  // merge may run from another folder).
  bool write_shard_manifest() {
    if (!sharded_) return true;
    std::error_code ec;
    nlohmann::json m;
    m["assignment"] = fs::absolute(opt_.assignment, ec).lexically_normal().string();
    m["submissions"] = fs::absolute(sub_root_, ec).lexically_normal().string();
    m["shard"] = {{"index", opt_.shard.index + 1}, {"count", opt_.shard.count}};
    m["reference"] = opt_.reference;
    m["lint"] = opt_.lint;
    m["timeout_s"] = opt_.timeout_s;
    m["exercises"] = opt_.exercises;
    m["students"] = subs_.size();
    std::string e;
    const std::string path = (outp_ / kShardManifest).string();
    if (!write_file_atomic(path, m.dump(1) + "\n", &e)) return stop(path, rule_id::kGradeIo, "cannot write: " + e);
    out_ << "shard " << opt_.shard.text() << ": " << subs_.size() << " submission" << (subs_.size() == 1 ? "" : "s")
         << "\n";
    return true;
  }

  bool open_journal() {
    journal_path_ = (outp_ / "journal.jsonl").string();
    std::error_code ec;
    if (opt_.fresh) fs::remove(journal_path_, ec);
    std::string why;
    if (!journal_.open(journal_path_, why)) return stop(journal_path_, rule_id::kUsage, "cannot open the journal: " + why);
    return true;
  }

  // Merge: every job's result comes from a shard's journal; nothing is graded here.
  bool merge_shards() {
    if (opt_.merge_from.empty()) return true;
    std::set<std::string> wanted;
    for (const Job& j : jobs_) wanted.insert(j.key);
    ShardJournals merged = merge_shard_journals(opt_.merge_from, wanted, journal_, journal_path_, outp_.string(), err_);
    merged_explanations_ = std::move(merged.explanations);
    return merged.ok;
  }

  // The jobs the journal does not hold yet, and what each needs.
  bool plan_todo() {
    for (size_t i = 0; i < jobs_.size(); ++i)
      if (!journal_.find(jobs_[i].key, jobs_[i].hash)) todo_.push_back(i);
    if (!opt_.merge_from.empty() && !todo_.empty()) {
      err_ << "shadercheck merge: error: " << todo_.size() << " of " << jobs_.size()
           << " jobs have no result in the shards' journals (first: " << jobs_[todo_.front()].key
           << "): a shard is missing, did not finish, or graded other files; run it again and merge again\n";
      return false;
    }
    specs_.resize(todo_.size());
    for (size_t k = 0; k < todo_.size(); ++k) {
      const Job& j = jobs_[todo_[k]];
      JobSpec& sp = specs_[k];
      sp.exercise = &a_.exercises[j.exercise];
      sp.files = &subs_[j.student].exercises[j.exercise];
      sp.reference = reference_;
      if (j.graded < 0) continue;
      sp.graded = &sp.exercise->cases[static_cast<size_t>(j.graded)];
      sp.image_base = safe_file_stem(sp.graded->spec.name);
      if (sp.graded->visibility != Visibility::hidden) {
        sp.image_dir = (outp_ / "students" / subs_[j.student].id / "images").string();
        sp.expected_dir = (outp_ / "expected").string();
      }
    }
    return true;
  }

  // The sandbox admits the assignment's cases, the submissions and their grading
  // copies; images are written under the output folder.
  void start_workers() {
    PoolOptions base_pool;
    base_pool.jobs = opt_.jobs;
    base_pool.timeout_s = timeout_;
    WorkerSetup base;
    base.renderer = opt_.renderer;
    base.memory_limit_mb = memory_;
    std::vector<const CaseSpec*> drawn;
    for (const Exercise& e : a_.exercises)
      for (const GradedCase& c : e.cases) drawn.push_back(&c.spec);
    workers_ = prepare_workers(base, base_pool, drawn,
                               {{fs::absolute(sub_root_).string()}, {fs::absolute(outp_).string()}}, opt_.sandbox);
  }

  // A job function for the pool. Each worker makes its renderer on its first job,
  // after the fork (GL drivers start threads, and threads do not survive fork).
  JobFn job_fn(const std::vector<JobSpec>& specs, std::shared_ptr<std::unique_ptr<GradeWorker>> worker) const {
    const WorkerSetup* setup = &workers_.setup;
    return [setup, &specs, worker](size_t k) -> CaseResult {
      if (!*worker) *worker = std::make_unique<GradeWorker>(*setup);
      return (*worker)->run(specs[k]);
    };
  }

  // The grader's own limits must let the reference shaders render: otherwise every
  // student would read "crash" or "memory" for a limit the instructor set too low.
  bool check_limits() {
    if (todo_.empty()) return true;
    // The checking workers fork from the process the grading workers fork from, with the
    // same mappings: the image module counts towards RLIMIT_AS (hundreds of MiB of address
    // space on Debian 13), so a check without it passed limits the real workers then failed
    // under (every student's case an error).
    preload_image_module();
    ExerciseFiles own;  // no stage submitted: each case's own (reference) shaders
    own.ok = true;
    std::vector<JobSpec> checks;
    // Every case, not each exercise's first: cases of one exercise need different memory
    // (materials-gold ran out at 740 MiB on Debian 12 where materials-default rendered).
    for (const Exercise& e : a_.exercises)
      for (const GradedCase& c : e.cases) {
        JobSpec j;
        j.exercise = &e;
        j.graded = &c;
        j.files = &own;
        j.reference = reference_;
        checks.push_back(j);
      }
    PoolOptions first = workers_.pool;
    first.jobs = std::min<int>(opt_.jobs, static_cast<int>(checks.size()));
    // The first problem ends the check: the rest would only wait out their time limits
    // (under a tight limit a driver can stall instead of failing, 10 s a case).
    int found[2] = {-1, -1};
    if (::pipe2(found, O_CLOEXEC) == 0) first.cancel_fd = found[0];
    std::string problem;
    run_pool(
        checks.size(), first, job_fn(checks, std::make_shared<std::unique_ptr<GradeWorker>>()),
        [&](size_t k) {
          CaseResult r;
          r.name = checks[k].graded->spec.name;
          return r;
        },
        [&](size_t k, CaseResult&& r) {
          if (!problem.empty()) return;
          problem = limits_problem(checks[k].graded->spec.name, r, memory_, timeout_);
          if (!problem.empty() && found[1] >= 0) (void)!::write(found[1], "x", 1);
        });
    for (int fd : found)
      if (fd >= 0) ::close(fd);
    return problem.empty() || stop(opt_.assignment, rule_id::kGradeLimits, problem);
  }

  // Every job not in the journal, through the pool; each result is appended to the
  // journal as it comes. Interrupted: what finished is in the journal and in the
  // outputs; the rest is graded by the next run (the journal resumes it).
  PoolRun grade_jobs() {
    const bool terminal = opt_.progress < 0 ? ::isatty(STDOUT_FILENO) : opt_.progress == 1;
    const int already = static_cast<int>(jobs_.size() - todo_.size());
    if (already > 0 && !opt_.quiet)
      out_ << "resuming: " << already << " of " << jobs_.size() << " jobs already graded (journal)\n";
    Progress progress(out_, Progress::choose(terminal, opt_.quiet, Progress::Mode::lines),
                      static_cast<int>(jobs_.size()), already);
    InterruptScope interrupts;
    // Workers write expected and failure images: load the image module before they fork.
    if (!todo_.empty()) preload_image_module();
    SkeletonFn skeleton = [&](size_t k) {
      CaseResult r;
      const Job& j = jobs_[todo_[k]];
      r.name = j.graded >= 0 ? specs_[k].graded->spec.name
                             : std::string(grade_rules::kLintPrefix) + specs_[k].exercise->name;
      r.file = j.graded >= 0 ? specs_[k].graded->spec.file : "";
      return r;
    };
    auto record = [&](size_t k, const CaseResult& r) {
      const Job& j = jobs_[todo_[k]];
      append(journal_, journal_path_, j.key, j.hash, r);
      progress.step(subs_[j.student].name + " / " + (j.graded >= 0 ? r.name : "lint " + specs_[k].exercise->name),
                    verdict_name(r.verdict));
    };
    std::vector<size_t> again;  // todo indices to run once more, in fresh workers
    PoolRun ran = run_pool(todo_.size(), workers_.pool, job_fn(specs_, worker_), skeleton, [&](size_t k, CaseResult&& r) {
      if (r.verdict == Verdict::interrupted) return;
      if (out_of_resources(r, memory_)) return again.push_back(k);
      record(k, r);
    });
    if (!again.empty() && !ran.interrupted) {
      // A worker grows over its jobs (programs, goldens, the allocator's arenas): near the
      // memory limit a case can fail in a worker that has run others and render in a fresh
      // one. The fresh worker's answer is the case's, whatever ran before it.
      std::vector<JobSpec> specs;
      for (size_t k : again) specs.push_back(specs_[k]);
      PoolOptions fresh = workers_.pool;
      fresh.jobs = std::min<int>(fresh.jobs, static_cast<int>(again.size()));
      ran = run_pool(
          again.size(), fresh, job_fn(specs, std::make_shared<std::unique_ptr<GradeWorker>>()),
          [&](size_t i) { return skeleton(again[i]); },
          [&](size_t i, CaseResult&& r) {
            if (r.verdict != Verdict::interrupted) record(again[i], r);
          });
    }
    progress.finish();
    std::string why;
    if (!journal_.sync(why)) stop(journal_path_, rule_id::kGradeIo, "cannot sync the journal: " + why);
    return ran;
  }

  // A result appended to a journal; the first failure is reported and remembered.
  void append(Journal& journal, const std::string& path, const std::string& key, uint64_t hash,
              const CaseResult& r) {
    std::string why;
    if (journal.append(key, hash, r, why) || journal_failed_) return;
    stop(path, rule_id::kGradeIo, "cannot append to the journal: " + why);
    journal_failed_ = true;
  }

  // Explain jobs have a journal of their own (explain.jsonl, resumed the same way),
  // holding the shards' explanations too when merging.
  bool open_explain_journal() {
    explain_path_ = (outp_ / "explain.jsonl").string();
    std::error_code ec;
    if (opt_.fresh) fs::remove(explain_path_, ec);
    std::string why;
    if (!explained_.open(explain_path_, why)) return stop(explain_path_, rule_id::kUsage, "cannot open the journal: " + why);
    for (const auto& [key, e] : merged_explanations_)
      if (!explained_.append(key, e.hash, e.result, why))
        return stop(explain_path_, rule_id::kGradeIo, "cannot append to the journal: " + why);
    return true;
  }

  // Second pass: name the likely cause of each failing visible image. Explain jobs
  // have a time limit of their own, so they never eat into a student's and always
  // try every candidate: the same submission always gets the same explanation.
  PoolRun explain_failures() {
    std::vector<JobSpec> ex;
    std::vector<const Job*> ex_job;
    for (const Job& j : jobs_) {
      if (j.graded < 0) continue;
      const GradedCase& gc = a_.exercises[j.exercise].cases[static_cast<size_t>(j.graded)];
      const CaseResult* r = journal_.find(j.key, j.hash);
      if (gc.visibility == Visibility::hidden || !r || r->verdict != Verdict::fail) continue;
      // A blank render is explained too: one edit (the matrices, a position) often fixes it.
      if (explained_.find(j.key + grade_rules::kExplainSuffix, j.hash)) continue;
      JobSpec sp;
      sp.exercise = &a_.exercises[j.exercise];
      sp.graded = &gc;
      sp.files = &subs_[j.student].exercises[j.exercise];
      sp.explain = true;
      ex.push_back(sp);
      ex_job.push_back(&j);
    }
    if (ex.empty()) return PoolRun{};
    PoolOptions ep = workers_.pool;
    ep.timeout_s = explain_time_limit_s(timeout_);
    if (!opt_.quiet)
      out_ << "naming the likely cause of " << ex.size() << " failing image" << (ex.size() == 1 ? "" : "s") << "\n";
    return run_pool(
        ex.size(), ep, job_fn(ex, worker_),
        [&](size_t k) {
          CaseResult r;
          r.name = ex[k].graded->spec.name + grade_rules::kExplainSuffix;
          return r;
        },
        [&](size_t k, CaseResult&& r) {
          if (r.verdict == Verdict::interrupted) return;
          append(explained_, explain_path_, ex_job[k]->key + grade_rules::kExplainSuffix, ex_job[k]->hash, r);
        });
  }

  // Everything the outputs say, rebuilt from the journals alone.
  GradeBook gradebook() {
    GradeBook book = collect(a_, subs_, jobs_, journal_, timeout_, outp_, &explained_);
    // A merge reports the shards' jobs as run, as one run over the class would.
    book.jobs_run = static_cast<int>(opt_.merge_from.empty() ? todo_.size() : jobs_.size());
    book.jobs_resumed = static_cast<int>(opt_.merge_from.empty() ? jobs_.size() - todo_.size() : 0);
    book.wall_ms = ms_since(t0_);
    return book;
  }

  // Outputs, each written whole through a temporary file and rename. False when one
  // could not be written.
  bool write_outputs(const GradeBook& book) {
    bool ok = true;
    auto write = [&](const fs::path& path, const std::string& text) {
      std::string e;
      std::error_code ec;
      fs::create_directories(path.parent_path(), ec);
      if (!write_file_atomic(path.string(), text, &e)) ok = stop(path.string(), rule_id::kGradeIo, "cannot write: " + e);
    };
    write(outp_ / "gradebook.csv", gradebook_csv(book));
    write(outp_ / "results.json", results_json(book));
    write(outp_ / "summary.md", summary_md(book));
    for (const StudentOutcome& s : book.students) {
      fs::path dir = outp_ / "students" / s.submission->id;
      write(dir / "report.md", student_report_md(book, s));
      write(dir / "report.html", student_report_html(book, s));
    }
    if (one()) write(opt_.results_file, platform_results(opt_.platform, book, book.students.front()));
    return ok;
  }

  void print_summary(const GradeBook& book, bool written) {
    if (!opt_.quiet) {
      for (const StudentOutcome& s : book.students)
        out_ << "  " << s.submission->name << ": " << points_text(s.points) << " / " << points_text(s.max_points)
             << "\n";
    }
    char line[200];
    std::snprintf(line, sizeof(line), "graded %zu submission%s: %d jobs (%d run, %d from the journal) in %.2f s\n",
                  subs_.size(), subs_.size() == 1 ? "" : "s", book.jobs_total, book.jobs_run, book.jobs_resumed,
                  book.wall_ms / 1000.0);
    out_ << line;
    if (!written) {
      out_ << "some outputs could not be written (see the errors above): nothing in " << outp_.string()
           << " can be trusted until a run succeeds\n";
      return;
    }
    out_ << "wrote " << (outp_ / "gradebook.csv").string() << ", results.json, summary.md and "
         << book.students.size() << " student report" << (book.students.size() == 1 ? "" : "s") << " in "
         << (outp_ / "students").string() << "\n";
    if (one()) out_ << "wrote " << opt_.results_file << "\n";
  }

  const GradeOptions& opt_;
  std::ostream& out_;
  std::ostream& err_;
  Clock::time_point t0_;
  Assignment a_;
  bool reference_ = false;
  double timeout_ = 0;
  long memory_ = 0;
  std::string sub_root_;
  fs::path outp_;
  std::string work_dir_;
  FolderLock lock_;
  bool sharded_ = false;
  std::vector<Submission> subs_;
  std::vector<Job> jobs_;
  Journal journal_;
  std::string journal_path_;
  std::vector<std::pair<std::string, JournalEntry>> merged_explanations_;
  std::vector<size_t> todo_;
  std::vector<JobSpec> specs_;
  PreparedWorkers workers_;
  // One grade worker per forked process, shared by the grading and the explain pass.
  std::shared_ptr<std::unique_ptr<GradeWorker>> worker_ = std::make_shared<std::unique_ptr<GradeWorker>>();
  bool journal_failed_ = false;
  Journal explained_;
  std::string explain_path_;
};

}  // namespace

// `shadercheck grade`: the whole run. Load the assignment and the submissions,
// run every (student, case) job not already in the journal in the worker pool,
// then rebuild every output from the journal and write it atomically.
int run_grade(const GradeOptions& opt, std::ostream& out, std::ostream& err) { return GradeRun(opt, out, err).run(); }

}  // namespace sc::grade
