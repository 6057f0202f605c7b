// Reads the members of a .zip submission into memory (libzip), with limits, so that a
// hostile archive (a zip bomb, a path like ../../etc, a truncated file) can
// neither fill the disk nor escape the grading folder: nothing is extracted by
// name, members are only read into memory up to a size cap.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sc::grade {

struct ZipEntry {
  std::string name;          // as stored (may contain folders, any bytes)
  uint64_t size = 0;         // uncompressed, as the directory claims
  uint64_t compressed = 0;
  uint16_t method = 0;       // 0 stored, 8 deflate, ... (what libzip supports is read)
  uint64_t index = 0;        // in the archive's directory
  bool encrypted = false;
  bool is_dir = false;
};

class ZipReader {
 public:
  ZipReader();
  ~ZipReader();
  ZipReader(const ZipReader&) = delete;
  ZipReader& operator=(const ZipReader&) = delete;
  // Reads the central directory; on failure `error()` says why.
  bool open(const std::string& path);
  const std::vector<ZipEntry>& entries() const { return entries_; }
  // Reads one member, failing (not truncating) when it is larger than `max_bytes`.
  bool read(const ZipEntry& e, uint64_t max_bytes, std::string& out, std::string& error) const;
  const std::string& error() const { return error_; }

 private:
  struct Archive;
  std::string data_;         // the archive (submissions are small; capped when read); libzip reads it in place
  std::unique_ptr<Archive> archive_;
  std::vector<ZipEntry> entries_;
  std::string error_;
};

}  // namespace sc::grade
