#include "run/golden_digests.h"

#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/text_util.h"
#include "image/image_io.h"

namespace fs = std::filesystem;

namespace sc {

std::string GoldenDigests::default_dir() {
  if (const char* d = std::getenv("SHADERCHECK_CACHE_DIR")) return std::string(d) == "off" ? "" : d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/shadercheck";
  const char* home = std::getenv("HOME");
  if (!home || !*home) {
    const passwd* pw = ::getpwuid(::getuid());
    home = pw ? pw->pw_dir : nullptr;
  }
  return home ? std::string(home) + "/.cache/shadercheck" : "";
}

bool GoldenDigests::file_key(const std::string& golden_path, Digest& key) const {
  std::string bytes;
  if (!read_text_file(golden_path, bytes)) return false;
  key = digest_of(bytes.data(), bytes.size());
  return true;
}

bool GoldenDigests::lookup(const Digest& key, GoldenFacts& out) {
  auto it = memory_.find({key.a, key.b});
  if (it != memory_.end()) {
    out = it->second;
    return true;
  }
  if (dir_.empty()) return false;
  std::string text;
  if (!read_text_file(dir_ + "/" + key.hex(), text)) return false;
  std::istringstream in(text);
  std::string version, pixels;
  GoldenFacts f;
  int constant = 0;
  if (!(in >> version >> pixels >> f.width >> f.height >> f.channels >> constant) || version != "v1" ||
      !Digest::from_hex(pixels, f.pixels))
    return false;  // unreadable entries are ignored, and rewritten on the next store
  f.constant = constant != 0;
  memory_[{key.a, key.b}] = f;
  out = f;
  return true;
}

void GoldenDigests::store(const Digest& key, const GoldenFacts& f) {
  memory_[{key.a, key.b}] = f;
  if (dir_.empty()) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  std::ostringstream os;
  os << "v1 " << f.pixels.hex() << ' ' << f.width << ' ' << f.height << ' ' << f.channels << ' '
     << (f.constant ? 1 : 0) << '\n';
  write_file_atomic(dir_ + "/" + key.hex(), os.str());  // a cache: failure to write is not an error
}

Digest pixel_digest(const Image& img, bool as_8bit) {
  Hasher h;
  const int dims[3] = {img.width, img.height, img.channels};
  h.update(dims, sizeof(dims));
  if (as_8bit) {
    unsigned char codes[4096];  // hashed in chunks: no per-case allocation
    const size_t n = img.pixels.size();
    for (size_t i = 0; i < n; i += sizeof(codes)) {
      size_t m = std::min(sizeof(codes), n - i);
      for (size_t j = 0; j < m; ++j) codes[j] = quantize_8bit_code(img.pixels[i + j]);
      h.update(codes, m);
    }
  } else {
    h.update(img.pixels.data(), img.pixels.size() * sizeof(float));
  }
  return h.finish();
}

}  // namespace sc
