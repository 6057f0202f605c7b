// A 128-bit non-cryptographic digest (two independent 64-bit lanes), used to
// recognise a render identical to its golden without decoding the golden.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace sc {

struct Digest {
  uint64_t a = 0, b = 0;
  bool operator==(const Digest& o) const { return a == o.a && b == o.b; }
  bool operator!=(const Digest& o) const { return !(*this == o); }
  std::string hex() const;
  static bool from_hex(const std::string& s, Digest& out);
};

class Hasher {
 public:
  void update(const void* data, size_t n);
  Digest finish() const;

 private:
  uint64_t a_ = 0x9E3779B97F4A7C15ull, b_ = 0xC2B2AE3D27D4EB4Full;
  uint64_t length_ = 0;
  unsigned char tail_[8] = {};
  size_t tail_len_ = 0;
  void mix(uint64_t k);
};

Digest digest_of(const void* data, size_t n);

}  // namespace sc
