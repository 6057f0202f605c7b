// libFuzzer target: any bytes as a student's .zip (grade/zip_reader.cpp): open it
// and read every member under the grader's size limit.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "grade/zip_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/dev/shm/sc-fuzz-zip-" + std::to_string(::getpid()) + ".zip";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  sc::grade::ZipReader zip;
  if (zip.open(path)) {
    for (const auto& e : zip.entries()) {
      std::string out, why;
      zip.read(e, 1 << 20, out, why);
    }
  }
  return 0;
}
