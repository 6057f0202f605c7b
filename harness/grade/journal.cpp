#include "grade/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/text_util.h"
#include "report/result_json.h"

namespace sc::grade {

Journal::~Journal() {
  std::string ignored;
  if (fd_ >= 0) sync(ignored);
  if (fd_ >= 0) ::close(fd_);
}

bool Journal::sync(std::string& error) {
  if (!dirty_) return true;
  dirty_ = false;
  last_sync_ = std::chrono::steady_clock::now();
  if (::fsync(fd_) != 0) {
    error = std::strerror(errno);
    return false;
  }
  return true;
}

namespace {

constexpr size_t kMaxJournalBytes = size_t{16} << 30;

// The entries of a journal's text; returns the length of its whole lines.
size_t parse_journal(const std::string& text, std::map<std::string, JournalEntry>& entries, int& loaded,
                     int& dropped) {
  // Only whole lines count: a line without its newline was being written when
  // the run died. The caller cuts it off so the next append starts on a line of its own.
  size_t keep = text.rfind('\n');
  keep = keep == std::string::npos ? 0 : keep + 1;
  if (keep < text.size()) ++dropped;
  size_t start = 0;
  while (start < keep) {
    size_t end = text.find('\n', start);
    std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    try {
      nlohmann::json j = nlohmann::json::parse(line);
      JournalEntry e;
      e.hash = std::stoull(j.at("hash").get<std::string>(), nullptr, 16);
      std::string why;
      if (!case_result_from_json(j.at("result").dump(), e.result, why)) {
        ++dropped;
        continue;
      }
      // A later line for the same key (a job graded again after its input changed) wins.
      entries[j.at("key").get<std::string>()] = std::move(e);
      ++loaded;
    } catch (const std::exception&) {
      ++dropped;
    }
  }
  return keep;
}

}  // namespace

bool Journal::read(const std::string& path, std::map<std::string, JournalEntry>& entries, int& dropped,
                   std::string& error) {
  std::string text;
  if (!read_text_file(path, text, &error, kMaxJournalBytes)) return false;
  int loaded = 0;
  parse_journal(text, entries, loaded, dropped);
  return true;
}

bool Journal::open(const std::string& path, std::string& error) {
  std::string text;
  // Absent is fine: a fresh run. No 64 MiB input cap here: a 2000-student class
  // writes ~50 MB of journal, and a journal read short would be truncated below.
  read_text_file(path, text, nullptr, kMaxJournalBytes);
  const size_t keep = parse_journal(text, entries_, loaded_, dropped_);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(keep)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
    error = std::strerror(errno);
    return false;
  }
  return true;
}

const CaseResult* Journal::find(const std::string& key, uint64_t hash) const {
  auto it = entries_.find(key);
  return it != entries_.end() && it->second.hash == hash ? &it->second.result : nullptr;
}

bool Journal::append(const std::string& key, uint64_t hash, const CaseResult& r, std::string& error) {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  nlohmann::json j;
  j["key"] = key;
  j["hash"] = hex;
  j["result"] = nlohmann::json::parse(case_result_to_json(r));
  std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  // One write per line (one writer: no O_APPEND needed); a kill mid-write leaves
  // at worst a line without its newline, which open() drops.
  const char* p = line.data();
  size_t n = line.size();
  while (n > 0) {
    ssize_t w = ::write(fd_, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      error = std::strerror(errno);
      return false;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  entries_[key] = JournalEntry{hash, r};
  dirty_ = true;
  if (std::chrono::steady_clock::now() - last_sync_ >= std::chrono::milliseconds(200)) return sync(error);
  return true;
}

}  // namespace sc::grade
