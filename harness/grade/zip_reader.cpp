#include "grade/zip_reader.h"

#include <zlib.h>

#include <cstring>
#include <fstream>

namespace sc::grade {
namespace {

constexpr uint64_t kMaxArchiveBytes = 64ull << 20;  // a lab submission is a few KiB
constexpr size_t kMaxEntries = 10000;

uint32_t u32(const std::string& d, size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(d.data() + at);
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
uint16_t u16(const std::string& d, size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(d.data() + at);
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}

}  // namespace

bool ZipReader::open(const std::string& path) {
  entries_.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error_ = "cannot open the archive";
    return false;
  }
  in.seekg(0, std::ios::end);
  auto size = static_cast<uint64_t>(in.tellg());
  if (size > kMaxArchiveBytes) {
    error_ = "the archive is " + std::to_string(size >> 20) + " MiB; archives are limited to 64 MiB";
    return false;
  }
  in.seekg(0);
  data_.assign(size, '\0');
  in.read(data_.data(), static_cast<std::streamsize>(size));
  if (!in) {
    error_ = "cannot read the archive";
    return false;
  }
  // The end-of-central-directory record sits in the last 22 + 65535 bytes.
  if (size < 22) {
    error_ = "not a zip archive (too short)";
    return false;
  }
  size_t eocd = std::string::npos;
  size_t lowest = size > 22 + 65535 ? size - 22 - 65535 : 0;
  for (size_t i = size - 22 + 1; i-- > lowest;)
    if (u32(data_, i) == 0x06054b50) {
      eocd = i;
      break;
    }
  if (eocd == std::string::npos) {
    error_ = "not a zip archive (no central directory)";
    return false;
  }
  uint16_t count = u16(data_, eocd + 10);
  uint64_t dir_size = u32(data_, eocd + 12), dir_off = u32(data_, eocd + 16);
  if (dir_off + dir_size > eocd || count > kMaxEntries) {
    error_ = "damaged zip archive (central directory out of range)";
    return false;
  }
  size_t at = dir_off;
  for (uint16_t k = 0; k < count; ++k) {
    if (at + 46 > eocd || u32(data_, at) != 0x02014b50) {
      error_ = "damaged zip archive (bad directory entry)";
      return false;
    }
    ZipEntry e;
    uint16_t flags = u16(data_, at + 8);
    e.method = u16(data_, at + 10);
    e.compressed = u32(data_, at + 20);
    e.size = u32(data_, at + 24);
    uint16_t name_len = u16(data_, at + 28), extra_len = u16(data_, at + 30), comment_len = u16(data_, at + 32);
    e.local_offset = u32(data_, at + 42);
    if (at + 46 + name_len > eocd) {
      error_ = "damaged zip archive (name out of range)";
      return false;
    }
    e.name = data_.substr(at + 46, name_len);
    e.is_dir = !e.name.empty() && e.name.back() == '/';
    if (flags & 1) e.method = 0xffff;  // encrypted: reported as unsupported when read
    entries_.push_back(std::move(e));
    at += 46 + name_len + extra_len + comment_len;
  }
  return true;
}

bool ZipReader::read(const ZipEntry& e, uint64_t max_bytes, std::string& out, std::string& error) const {
  out.clear();
  if (e.size > max_bytes) {
    error = "too large";
    return false;
  }
  size_t at = e.local_offset;
  if (at + 30 > data_.size() || u32(data_, at) != 0x04034b50) {
    error = "damaged zip member";
    return false;
  }
  size_t start = at + 30 + u16(data_, at + 26) + u16(data_, at + 28);
  if (start + e.compressed > data_.size()) {
    error = "damaged zip member (truncated)";
    return false;
  }
  if (e.method == 0) {
    if (e.compressed != e.size) {
      error = "damaged zip member (sizes differ)";
      return false;
    }
    out = data_.substr(start, e.compressed);
    return true;
  }
  if (e.method != 8) {
    error = e.method == 0xffff ? "encrypted zip member" : "unsupported zip compression method " + std::to_string(e.method);
    return false;
  }
  // Inflate into a buffer one byte larger than allowed, so a member that lies
  // about its size is caught instead of filling memory.
  z_stream zs;
  std::memset(&zs, 0, sizeof(zs));
  if (inflateInit2(&zs, -MAX_WBITS) != Z_OK) {
    error = "cannot inflate";
    return false;
  }
  out.resize(static_cast<size_t>(max_bytes) + 1);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data_.data() + start));
  zs.avail_in = static_cast<uInt>(e.compressed);
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  int rc = inflate(&zs, Z_FINISH);
  size_t produced = out.size() - zs.avail_out;
  inflateEnd(&zs);
  if (produced > max_bytes) {
    out.clear();
    error = "too large";
    return false;
  }
  if (rc != Z_STREAM_END) {
    out.clear();
    error = "damaged zip member (deflate data)";
    return false;
  }
  out.resize(produced);
  return true;
}

}  // namespace sc::grade
