#include "core/digest.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sc {
namespace {

inline uint64_t rotl(uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }

inline uint64_t fmix(uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdull;
  k ^= k >> 33;
  k *= 0xc4ceb9fe1a85ec53ull;
  k ^= k >> 33;
  return k;
}

}  // namespace

void Hasher::mix(uint64_t k) {
  a_ = rotl(a_ ^ (k * 0x87c37b91114253d5ull), 31) * 0x4cf5ad432745937full + 0x52dce729;
  b_ = rotl(b_ ^ (rotl(k, 29) * 0x4cf5ad432745937full), 27) * 0x87c37b91114253d5ull + 0x38495ab5;
}

void Hasher::update(const void* data, size_t n) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  length_ += n;
  while (tail_len_ > 0 && tail_len_ < 8 && n > 0) {
    tail_[tail_len_++] = *p++;
    --n;
  }
  if (tail_len_ == 8) {
    uint64_t k;
    std::memcpy(&k, tail_, 8);
    mix(k);
    tail_len_ = 0;
  }
  for (; n >= 8; n -= 8, p += 8) {
    uint64_t k;
    std::memcpy(&k, p, 8);
    mix(k);
  }
  std::memcpy(tail_, p, n);
  tail_len_ = n;
}

Digest Hasher::finish() const {
  uint64_t a = a_, b = b_;
  uint64_t k = 0;
  std::memcpy(&k, tail_, tail_len_);
  a ^= k * 0x87c37b91114253d5ull;
  b ^= rotl(k, 17) * 0x4cf5ad432745937full;
  a ^= length_;
  b ^= length_ * 0x9E3779B97F4A7C15ull;
  a += b;
  b += a;
  return Digest{fmix(a), fmix(b ^ 0x5bd1e995)};
}

Digest digest_of(const void* data, size_t n) {
  Hasher h;
  h.update(data, n);
  return h.finish();
}

std::string Digest::hex() const {
  char buf[33];
  std::snprintf(buf, sizeof(buf), "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return buf;
}

bool Digest::from_hex(const std::string& s, Digest& out) {
  if (s.size() != 32 || s.find_first_not_of("0123456789abcdef") != std::string::npos) return false;
  out.a = std::strtoull(s.substr(0, 16).c_str(), nullptr, 16);
  out.b = std::strtoull(s.substr(16).c_str(), nullptr, 16);
  return true;
}

}  // namespace sc
