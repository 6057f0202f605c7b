// .zip submissions through libzip (Debian's libzip-dev): zip64, data descriptors
// and CRC checks come from the library; the limits (archive size, member count,
// member size while inflating) stay ours.
#include "grade/zip_reader.h"

#include <zip.h>

#include <fstream>

namespace sc::grade {
namespace {

constexpr uint64_t kMaxArchiveBytes = 64ull << 20;  // a lab submission is a few KiB
constexpr size_t kMaxEntries = 10000;

}  // namespace

struct ZipReader::Archive {
  zip_t* zip = nullptr;
  ~Archive() {
    if (zip) zip_discard(zip);
  }
};

ZipReader::ZipReader() = default;
ZipReader::~ZipReader() = default;

bool ZipReader::open(const std::string& path) {
  entries_.clear();
  archive_.reset();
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
  zip_error_t ze;
  zip_error_init(&ze);
  zip_source_t* src = zip_source_buffer_create(data_.data(), data_.size(), 0, &ze);
  if (!src) {
    error_ = std::string("cannot read the archive: ") + zip_error_strerror(&ze);
    zip_error_fini(&ze);
    return false;
  }
  zip_t* z = zip_open_from_source(src, ZIP_RDONLY, &ze);
  if (!z) {
    const int code = zip_error_code_zip(&ze);
    error_ = code == ZIP_ER_NOZIP   ? "not a zip archive"
             : code == ZIP_ER_INCONS ? "damaged zip archive (its directory is inconsistent)"
                                     : std::string("damaged zip archive (") + zip_error_strerror(&ze) + ")";
    zip_source_free(src);
    zip_error_fini(&ze);
    return false;
  }
  zip_error_fini(&ze);
  archive_ = std::make_unique<Archive>();
  archive_->zip = z;
  const zip_int64_t count = zip_get_num_entries(z, 0);
  if (count < 0 || static_cast<uint64_t>(count) > kMaxEntries) {
    error_ = "the archive has " + std::to_string(count) + " members; archives are limited to " +
             std::to_string(kMaxEntries);
    archive_.reset();
    return false;
  }
  for (zip_int64_t i = 0; i < count; ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_NAME)) {
      error_ = "damaged zip archive (bad directory entry)";
      archive_.reset();
      return false;
    }
    ZipEntry e;
    e.name = st.name;
    e.index = static_cast<uint64_t>(i);
    e.size = (st.valid & ZIP_STAT_SIZE) ? st.size : 0;
    e.compressed = (st.valid & ZIP_STAT_COMP_SIZE) ? st.comp_size : 0;
    e.method = (st.valid & ZIP_STAT_COMP_METHOD) ? static_cast<uint16_t>(st.comp_method) : 0;
    e.encrypted = (st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE;
    e.is_dir = !e.name.empty() && e.name.back() == '/';
    entries_.push_back(std::move(e));
  }
  return true;
}

bool ZipReader::read(const ZipEntry& e, uint64_t max_bytes, std::string& out, std::string& error) const {
  out.clear();
  if (!archive_) {
    error = "the archive is not open";
    return false;
  }
  if (e.size > max_bytes) {
    error = "too large";
    return false;
  }
  if (e.encrypted) {
    error = "encrypted zip member";
    return false;
  }
  if (!zip_compression_method_supported(static_cast<zip_int32_t>(e.method), 0)) {
    error = "unsupported zip compression method " + std::to_string(e.method);
    return false;
  }
  zip_file_t* f = zip_fopen_index(archive_->zip, e.index, 0);
  if (!f) {
    error = std::string("damaged zip member (") + zip_strerror(archive_->zip) + ")";
    return false;
  }
  // Read one byte more than allowed, so a member that lies about its size is
  // caught instead of filling memory.
  out.resize(static_cast<size_t>(max_bytes) + 1);
  size_t got = 0;
  bool failed = false;
  while (got < out.size()) {
    zip_int64_t n = zip_fread(f, out.data() + got, out.size() - got);
    if (n < 0) {
      failed = true;
      break;
    }
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  if (failed) {
    const int code = zip_error_code_zip(zip_file_get_error(f));
    error = code == ZIP_ER_CRC ? "damaged zip member (CRC error: the file's data does not match its checksum, "
                                 "so it was damaged in the upload or in zipping; zip it again)"
                               : std::string("damaged zip member (") + zip_file_strerror(f) + ")";
    zip_fclose(f);
    out.clear();
    return false;
  }
  zip_fclose(f);
  if (got > max_bytes) {
    out.clear();
    error = "too large";
    return false;
  }
  out.resize(got);
  return true;
}

}  // namespace sc::grade
