#include "core/shard.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "core/digest.h"

namespace sc {
namespace {

bool parse_int(const char* text, long long& out) {
  if (!text || !*text) return false;
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(text, &end, 10);
  if (errno != 0 || *end != '\0') return false;
  out = v;
  return true;
}

constexpr long long kMaxShards = 1000000;

}  // namespace

bool parse_shard(const std::string& text, Shard& out, std::string& error) {
  auto slash = text.find('/');
  long long k = 0, n = 0;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash).c_str(), k) ||
      !parse_int(text.substr(slash + 1).c_str(), n)) {
    error = "--shard takes K/N (for example 2/4: the second of four shards), not '" + text + "'";
    return false;
  }
  if (n < 1 || n > kMaxShards || k < 1 || k > n) {
    error = "--shard " + text + ": K must be between 1 and N, and N between 1 and " + std::to_string(kMaxShards);
    return false;
  }
  out.index = static_cast<int>(k - 1);
  out.count = static_cast<int>(n);
  out.source = "--shard";
  return true;
}

bool shard_from_environment(Shard& out, std::string& error) {
  out = Shard{};
  if (const char* total = std::getenv("TEST_TOTAL_SHARDS")) {
    long long n = 0, i = 0;
    if (!parse_int(total, n) || !parse_int(std::getenv("TEST_SHARD_INDEX"), i) || n < 1 || n > kMaxShards || i < 0 ||
        i >= n) {
      error = "TEST_TOTAL_SHARDS / TEST_SHARD_INDEX (Bazel) do not name a shard: '" + std::string(total) + "' / '" +
              (std::getenv("TEST_SHARD_INDEX") ? std::getenv("TEST_SHARD_INDEX") : "") + "'";
      return false;
    }
    // Bazel asks test runners that shard to touch this file (and fails a sharded
    // test that does not, with --incompatible_check_sharding_support).
    if (const char* status = std::getenv("TEST_SHARD_STATUS_FILE"); status && *status) {
      int fd = ::open(status, O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
      if (fd >= 0) ::close(fd);
    }
    out.index = static_cast<int>(i);
    out.count = static_cast<int>(n);
    out.source = "TEST_SHARD_INDEX";
    return true;
  }
  if (const char* id_text = std::getenv("SLURM_ARRAY_TASK_ID")) {
    long long id = 0, lo = 0, hi = 0, step = 1, count = 0;
    const bool have_min = parse_int(std::getenv("SLURM_ARRAY_TASK_MIN"), lo);
    const bool have_max = parse_int(std::getenv("SLURM_ARRAY_TASK_MAX"), hi);
    if (const char* s = std::getenv("SLURM_ARRAY_TASK_STEP"); s && !parse_int(s, step)) step = 0;
    const bool have_count = parse_int(std::getenv("SLURM_ARRAY_TASK_COUNT"), count);
    if (!parse_int(id_text, id) || !have_min || step < 1 || (!have_count && !have_max)) {
      error = "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_MIN, _MAX/_COUNT or _STEP are missing or not numbers";
      return false;
    }
    if (!have_count) count = (hi - lo) / step + 1;
    const long long k = (id - lo) / step;
    if (id < lo || (id - lo) % step != 0 || k >= count || count > kMaxShards) {
      error = "Slurm array task " + std::to_string(id) + " is not one of " + std::to_string(count) +
              " evenly spaced tasks from " + std::to_string(lo) +
              " (use --array=A-B or A-B:STEP, or pass --shard K/N yourself)";
      return false;
    }
    out.index = static_cast<int>(k);
    out.count = static_cast<int>(count);
    out.source = "SLURM_ARRAY_TASK_ID";
    return true;
  }
  return true;
}

bool resolve_shard(const std::string& flag, Shard& out, std::string& error) {
  if (!flag.empty()) return parse_shard(flag, out, error);
  return shard_from_environment(out, error);
}

int shard_of(const std::string& key, int count) {
  if (count <= 1) return 0;
  const Digest d = digest_of(key.data(), key.size());
  return static_cast<int>((d.a ^ (d.b >> 1)) % static_cast<uint64_t>(count));
}

}  // namespace sc
