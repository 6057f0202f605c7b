// The grading journal: one JSON line per finished (student, case) job, written
// with one write() as each finishes, so a run killed at any moment (SIGKILL
// included: the kernel keeps what was written) loses at most the jobs in
// flight. fsync, which only matters if the machine itself goes down, runs at
// most every 200 ms and at close (one per line cost ~6 ms, 15% of a job). A restart loads it, drops a torn last line,
// and skips every job whose key and input hash it already holds; the final
// reports are rebuilt from it, so no row is lost or counted twice.
#pragma once
#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "run/case_result.h"

namespace sc::grade {

struct JournalEntry {
  uint64_t hash = 0;   // of the job's inputs (submission texts, case, expected image)
  CaseResult result;
};

class Journal {
 public:
  ~Journal();
  // Opens (creating) `path`, loads the entries, truncates a torn tail. False + `error` on failure.
  bool open(const std::string& path, std::string& error);
  // The entry for `key` when its hash matches, else null.
  const CaseResult* find(const std::string& key, uint64_t hash) const;
  // Appends one line (fsync'd within 200 ms); the entry is also kept in memory.
  bool append(const std::string& key, uint64_t hash, const CaseResult& r, std::string& error);
  bool sync(std::string& error);  // fsync now
  // Reads another journal's whole lines without opening it for writing (merge of
  // shards): the entries, and how many lines were unreadable.
  static bool read(const std::string& path, std::map<std::string, JournalEntry>& entries, int& dropped,
                   std::string& error);
  const std::map<std::string, JournalEntry>& entries() const { return entries_; }
  int loaded() const { return loaded_; }
  int dropped() const { return dropped_; }  // unreadable lines ignored (a torn tail)

 private:
  int fd_ = -1;
  bool dirty_ = false;
  std::chrono::steady_clock::time_point last_sync_{};
  std::map<std::string, JournalEntry> entries_;
  int loaded_ = 0, dropped_ = 0;
};

}  // namespace sc::grade
