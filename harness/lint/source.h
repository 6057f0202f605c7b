// A shader's text as the linter sees it: #include expanded (with a map from every
// expanded line back to the file and line it came from), a token list without
// comments or preprocessor lines, the comments (for NOLINT), #version, and the
// global in/out/uniform declarations found by a token scan (the AST's linker
// objects carry no declaration lines, see docs/LINT.md).
#pragma once
#include <string>
#include <vector>

#include "core/diagnostic.h"

namespace sc::lint {

struct Token {
  enum class Kind { identifier, number, punct };
  Kind kind = Kind::punct;
  std::string text;
  int line = 0;    // 1-based, in the expanded text
  int column = 0;  // 1-based
};

struct Comment {
  std::string text;  // without the // or /* */ markers
  int line = 0;      // expanded line where the comment starts
};

// A global `in`, `out`, `uniform`, `attribute` or `varying` declaration.
struct Declaration {
  std::string storage;                  // "in", "out", "uniform", "attribute", "varying"
  std::vector<std::string> qualifiers;  // flat, smooth, noperspective, centroid, layout(...) text
  std::string type;                     // "vec3", "Material"; the block name for a block
  std::string name;                     // variable (or block instance) name; "" for a nameless block
  bool is_block = false;
  int line = 0, column = 0;             // of the name, expanded coordinates
};

struct Origin {
  int file = 0;  // index into SourceText::files
  int line = 0;  // 1-based line in that file
};

struct SourceText {
  std::vector<std::string> files;     // files[0] is the shader itself, then included files
  std::vector<std::string> contents;  // text of each file, for caret excerpts
  std::string text;                   // the expanded text given to the compilers
  std::vector<Origin> origins;        // origins[i] is where expanded line i+1 came from
  Diagnostics diagnostics;            // include problems

  // Maps an expanded line to the file and line it came from (line 0 stays 0 in files[0]).
  Origin origin(int expanded_line) const;
  const std::string& file_of(int expanded_line) const { return files[origin(expanded_line).file]; }
};

// Reads `path` and expands `#include "x"` / `#include <x>` lines: "x" is looked up
// beside the including file first, then in `include_dirs`; <x> only in
// `include_dirs`. Each file is included at most once per chain (a cycle is an error).
// Returns false (with a diagnostic) only when `path` itself cannot be read.
bool load_source(const std::string& path, const std::vector<std::string>& include_dirs, SourceText& out);
// Same, from text in memory (tests); includes are resolved against `path`'s folder.
void load_source_text(const std::string& path, const std::string& text, const std::vector<std::string>& include_dirs,
                      SourceText& out);

struct ScannedSource {
  std::vector<Token> tokens;
  std::vector<Comment> comments;
  int version = 0;          // 0 = no #version
  std::string profile;      // "core", "compatibility", "es" or ""
  int version_line = 0;
  std::vector<Declaration> declarations;
};

ScannedSource scan_source(const std::string& text);

// The declaration of `name` with one of `storages`, or null.
const Declaration* find_declaration(const ScannedSource& s, const std::string& name,
                                    std::initializer_list<const char*> storages);

}  // namespace sc::lint
