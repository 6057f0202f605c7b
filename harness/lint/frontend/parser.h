// The linter's GLSL front end: preprocessing, a recursive-descent parser for desktop
// GLSL 1.30-4.60 (and ES 3.x), name resolution, type inference and constant folding,
// into the SyntaxTree of lint/frontend/ast.h.
//
//   std::unique_ptr<SyntaxTree> tree = parse_glsl(text, {Stage::fragment});
//   tree->complete      // no syntax error: the rules may trust the whole tree
//   tree->diagnostics   // syntax errors (rule "syntax"), located in `text`
//
// A pure function of its input: it never throws, exits or prints for bad input,
// never recurses deeper than kMaxNesting levels of the input, and takes time about
// linear in the input, so a fuzzer can call it directly.
#pragma once
#include <memory>
#include <string_view>

#include "core/glsl_lexer.h"
#include "lint/frontend/ast.h"
#include "lint/stage.h"

namespace sc::lint {

struct ParseOptions {
  Stage stage = Stage::fragment;  // which built-in variables exist (gl_Position, gl_FragCoord ...)
};

std::unique_ptr<SyntaxTree> parse_glsl(std::string_view text, const ParseOptions& options = {});
// The same, from text the caller has lexed already.
std::unique_ptr<SyntaxTree> parse_glsl(const glsl::LexedText& lexed, const ParseOptions& options = {});

}  // namespace sc::lint
