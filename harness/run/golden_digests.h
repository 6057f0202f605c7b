// Remembers, per golden file content, a digest of the golden's decoded pixels, so
// a render identical to its golden passes without decoding the golden (decoding
// a 256x256 PNG costs more than drawing the case). Looked up in memory (a
// worker's life), in the user's cache folder (one small file per golden content)
// and in `.shadercheck-digests` beside the goldens, which `bless` writes so that
// a fresh CI checkout starts warm. The key is a digest of the golden file's
// bytes: an edited golden is a different key, so an entry can never vouch for
// pixels it was not computed from.
#pragma once
#include <map>
#include <string>
#include <vector>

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
  bool lookup(const Digest& key, const std::string& golden_path, GoldenFacts& out);
  void store(const Digest& key, const GoldenFacts& facts);

 private:
  void load_sidecar(const std::string& folder);

  std::string dir_;
  std::map<std::pair<uint64_t, uint64_t>, GoldenFacts> memory_;
  std::map<std::string, bool> sidecars_loaded_;
};

// The file beside goldens that lists their digests.
constexpr const char* kDigestSidecar = ".shadercheck-digests";

// Rewrites the sidecar of each folder holding one of `goldens`: one entry per
// golden image now in that folder (stale entries dropped). Decodes each golden,
// so call it where image decoding is allowed (bless's parent, after the workers).
// Returns the sidecars written.
std::vector<std::string> refresh_digest_sidecars(const std::vector<std::string>& goldens);

// What the pixel digest covers: for PNG goldens the 8-bit codes the render
// quantises to (the same codes the golden decodes from); for EXR the floats.
// `all_finite`, when given, is set to whether every value is finite (checked in
// the same pass: NaN quantises to 0 in a PNG, so a caller must not trust a match
// of a non-finite render).
Digest pixel_digest(const Image& img, bool as_8bit, bool* all_finite = nullptr);

}  // namespace sc
