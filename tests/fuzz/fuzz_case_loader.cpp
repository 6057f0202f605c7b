// libFuzzer target: any bytes as a case file (the YAML reader, structure check
// and every value check of cases/case_loader.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "cases/case_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sc::load_case_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz/cases/case.yaml");
  return 0;
}
