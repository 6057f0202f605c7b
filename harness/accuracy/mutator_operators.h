// Mutation operators that model what students get wrong in the lab, kept apart
// from the tokenizer and the original operators (mutator.cpp) so either can
// change alone. Each works on the token list and reports edits through `emit`:
//   drop-factor    one factor of a product left out: lightColor * x -> x,
//                  diff * light.diffuse -> diff, mat3(...) * aNormal -> aNormal
//   const-vector   a vec3 uniform replaced by white: lightColor -> vec3(1.0)
//                  (the handout's "visualise lightColor as vec3(1.0)")
//   exponent       pow(b, e) -> pow(b, 32.0) (a hard-coded shininess), pow(b, e * 2.0), pow(b, e * 0.5)
//   view-space     a position in view space instead of world space:
//                  model * p -> view * model * p where the shader declares `view`
//   add-normalize  normalize() around a vector that is already normalize()d: an
//                  equivalent mutant, with the proof
//   clamp-sum      clamp(a + b + c, 0.0, 1.0): the sum clamped before it is
//                  multiplied, instead of only the final colour
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "accuracy/mutator_tokens.h"

namespace sc {

// (operator id, first token of the edit, byte range [begin, end) replaced, the
// replacement, a proof of equivalence or "").
using MutantEmitter = std::function<void(const std::string& op, size_t first_token, size_t begin, size_t end,
                                         const std::string& replacement, const std::string& proof)>;

void student_mistakes(const std::string& source, const std::vector<Token>& tokens, const MutantEmitter& emit);

}  // namespace sc
