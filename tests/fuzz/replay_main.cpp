// Replays inputs through a libFuzzer target's LLVMFuzzerTestOneInput without libFuzzer,
// so the test suite's ordinary (gcc) build runs every fuzz target over its seeds and its
// regression corpus (tests/fuzz/corpus/): scripts/fuzz --replay. Searching for new inputs
// under ASan stays scripts/fuzz's job (docs/SECURITY.md "Fuzzing").
//   replay_TARGET FILE|DIR...   each DIR's regular files in name order
// Exits 0 when every input returned, 1 (naming the input) when one took over 10 s; a crash
// or a trap ends the process with its signal, after the input's name was printed.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

constexpr unsigned kSecondsPerInput = 10;  // scripts/fuzz's -timeout=10
char g_current[4096] = "";

void on_alarm(int) {
  static const char head[] = "replay: TIMEOUT (over 10 s) on ";
  (void)!write(2, head, sizeof head - 1);
  (void)!write(2, g_current, strlen(g_current));
  (void)!write(2, "\n", 1);
  _exit(1);
}

std::vector<std::string> inputs_of(const std::string& arg) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(arg, ec)) return {arg};
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(arg, ec))
    if (e.is_regular_file(ec)) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool replay(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", path.c_str());
    return false;
  }
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::snprintf(g_current, sizeof g_current, "%s", path.c_str());
  std::fprintf(stderr, "replay: %s\n", path.c_str());
  alarm(kSecondsPerInput);
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  alarm(0);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  signal(SIGALRM, on_alarm);
  size_t count = 0;
  bool ok = true;
  for (int i = 1; i < argc; ++i)
    for (const auto& path : inputs_of(argv[i])) {
      ok = replay(path) && ok;
      ++count;
    }
  std::printf("replayed %zu inputs\n", count);
  return ok ? 0 : 1;
}
