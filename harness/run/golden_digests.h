// Remembers, per golden file content, a digest of the golden's decoded pixels, so
// a render identical to its golden passes without decoding the golden (decoding
// a 256x256 PNG costs more than drawing the case). Kept in memory for a worker's
// life and on disk across runs, one small file per golden content. The key is a
// digest of the golden file's bytes: an edited golden is a different key, so an
// entry can never vouch for pixels it was not computed from.
#pragma once
#include <map>
#include <string>

#include "core/digest.h"
#include "core/image.h"

namespace sc {

struct GoldenFacts {
  Digest pixels;
  int width = 0, height = 0, channels = 0;
  bool constant = false;
};

class GoldenDigests {
 public:
  // `dir` empty: memory only.
  explicit GoldenDigests(std::string dir) : dir_(std::move(dir)) {}

  // $SHADERCHECK_CACHE_DIR, else $XDG_CACHE_HOME/shadercheck, else
  // $HOME/.cache/shadercheck; "" when SHADERCHECK_CACHE_DIR=off.
  static std::string default_dir();

  bool file_key(const std::string& golden_path, Digest& key) const;
  bool lookup(const Digest& key, GoldenFacts& out);
  void store(const Digest& key, const GoldenFacts& facts);

 private:
  std::string dir_;
  std::map<std::pair<uint64_t, uint64_t>, GoldenFacts> memory_;
};

// What the pixel digest covers: for PNG goldens the 8-bit codes the render
// quantises to (the same codes the golden decodes from); for EXR the floats.
Digest pixel_digest(const Image& img, bool as_8bit);

}  // namespace sc
