// libFuzzer target: any bytes as a worker's result message (run/result_codec.cpp):
// the parent decodes what a worker whose memory a shader may have corrupted sent.
#include <cstddef>
#include <cstdint>
#include <string>

#include "run/result_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sc::CaseResult r;
  std::string why;
  if (sc::decode_result(std::string(reinterpret_cast<const char*>(data), size), r, why)) {
    // What decodes must encode back to the same bytes.
    if (sc::encode_result(r) != std::string(reinterpret_cast<const char*>(data), size)) __builtin_trap();
  }
  return 0;
}
