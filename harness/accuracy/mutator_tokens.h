// The mutator's view of a shader: GLSL tokens with their byte offsets, comments
// and preprocessor lines skipped (#version must never change). Shared by the
// operators of mutator.cpp and mutator_operators.cpp.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace sc {

struct Token {
  enum Kind { ident, number, punct } kind;
  size_t begin, end;  // byte offsets into the source
  std::string text;
};

std::vector<Token> tokenize(const std::string& source);

}  // namespace sc
