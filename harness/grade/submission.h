// Finding a student's files. A submission is a folder or a .zip (members read
// into memory, never extracted by name); each exercise's files are picked by the
// assignment's patterns, read with a size cap, checked to be text, and a
// UTF-8-clean copy is written into the grading folder, which is what the workers
// compile and lint. Problems become the student's diagnostics, never the batch's.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "grade/assignment.h"

namespace sc::grade {

constexpr uint64_t kMaxShaderBytes = 1u << 20;  // 1 MiB: lab shaders are a few KiB

struct StageFile {
  bool submitted = false;   // false: the student does not submit this stage (case's own shader)
  std::string display;      // as the student named it: "specular.frag", "ex22/specular.frag"
  std::string path;         // the clean copy in the grading folder
  std::string text;
};

struct ExerciseFiles {
  bool ok = false;          // every submitted stage was found and readable
  StageFile vertex, fragment;
  Diagnostics problems;     // missing, ambiguous, too large, not text, not UTF-8 (a warning)
  bool identical_to_starter = false;
  uint64_t hash = 0;        // of the texts, for the journal: a changed file is graded again
};

struct Submission {
  std::string name;         // folder name or zip stem, as found (UTF-8-cleaned)
  std::string id;           // safe as a file name, unique in the batch
  std::string source;       // the folder or the .zip
  std::vector<std::string> files;  // every file seen, as displayed (for "found: ..." messages)
  std::vector<ExerciseFiles> exercises;  // parallel to Assignment::exercises
  Diagnostics problems;     // about the submission as a whole (unreadable zip, no files)
};

// Loads one submission (`path` is a folder or a .zip) and writes its clean copies
// under `work_dir`/ID/.
Submission load_submission(const std::string& path, const std::string& name, const std::string& id,
                           const Assignment& a, const std::string& work_dir);

// Every folder and .zip directly inside `dir`, sorted by name, loaded. Other
// entries are reported in `problems` (as warnings) and skipped.
// With `keep`, only the entries whose name it accepts are loaded (a shard's
// students); ids are still given over every entry, so they match an unsharded run.
std::vector<Submission> load_submissions(const std::string& dir, const Assignment& a, const std::string& work_dir,
                                         Diagnostics& problems,
                                         const std::function<bool(const std::string& name)>& keep = nullptr);

// Helpers, exposed for tests.
bool matches_pattern(const std::string& pattern, const std::string& file_name);  // "a|b", case-insensitive
uint64_t fnv1a(const std::string& s, uint64_t h = 1469598103934665603ull);

}  // namespace sc::grade
