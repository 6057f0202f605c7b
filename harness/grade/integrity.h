// Integrity checks: "did the student change the starter at all" and "which
// pairs of submissions are near-identical". Sources are normalised first -
// comments and white space dropped, every identifier that is not a GLSL
// keyword, type or built-in function replaced by one token - so renaming
// variables or reformatting does not hide a copy. Token 8-grams that also occur
// in the starter or reference code are ignored (as MOSS ignores base code):
// everyone copies the lab handout's lines, and that is not a copy of a peer.
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace sc::grade {

// Comments and white space removed; tokens separated by one space. With
// `anonymise`, non-GLSL identifiers become "$".
std::string normalize_source(const std::string& text, bool anonymise);

using Fingerprint = std::set<uint64_t>;  // hashes of token 8-grams
Fingerprint fingerprint(const std::string& text);

struct SimilarPair {
  size_t a = 0, b = 0;       // indices into the list given
  double similarity = 0;     // Jaccard of the fingerprints after removing base code, 0..1
  size_t shared = 0;         // distinctive 8-grams they share
};

// Pairs at or above `threshold` with at least `min_shared` distinctive 8-grams in
// common (so two tiny edits of the base are not "near-identical").
std::vector<SimilarPair> similar_pairs(const std::vector<Fingerprint>& prints, const Fingerprint& base,
                                       double threshold = 0.8, size_t min_shared = 12);

}  // namespace sc::grade
