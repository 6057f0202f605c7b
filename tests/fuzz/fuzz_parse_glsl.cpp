// libFuzzer target for the linter's front end: any bytes through parse_glsl() and the
// walks every rule makes (a shader in a pull request or a student's zip).
// scripts/fuzz builds and runs it with the other targets.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lint/ast_util.h"
#include "lint/frontend/ast_dump.h"
#include "lint/frontend/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  for (sc::lint::Stage stage : {sc::lint::Stage::vertex, sc::lint::Stage::fragment}) {
    sc::lint::ParseOptions options;
    options.stage = stage;
    std::unique_ptr<sc::lint::SyntaxTree> tree = sc::lint::parse_glsl(text, options);
    const sc::lint::TranslationUnit& unit = tree->unit;
    sc::lint::global_use(unit);
    sc::lint::local_definitions(unit);
    sc::lint::dump_tree(*tree);
  }
  return 0;
}
