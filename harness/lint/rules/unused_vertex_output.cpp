// unused-vertex-output: a vertex output the fragment shader never reads: work the
// vertex shader does for nothing, or the sign that the fragment shader uses something
// else where it meant this value.
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

class UnusedVertexOutput : public Rule {
 public:
  const char* id() const override { return "unused-vertex-output"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a vertex output that the fragment shader never reads"; }
  const char* help() const override {
    return "The vertex shader writes an output that no fragment input of the same name reads. Either the "
           "fragment shader misses a term that needs it (or spells it differently), or the output can go.";
  }
  void check_pair(const StageUnit& vs, const StageUnit& fs, Findings& out) const override {
    GlobalUse fuse = global_use(fs.root());
    for (const auto& d : vs.scan.declarations) {
      if ((d.storage != "out" && d.storage != "varying") || d.is_block) continue;
      if (fuse.read.count(d.name)) continue;
      bool declared = find_declaration(fs.scan, d.name, {"in", "varying"}) != nullptr;
      out.add(vs, d.line, d.column,
              "vertex output '" + d.name + "' is never read by the fragment shader" +
                  (declared ? " (it declares the input but does not use it)" : ""));
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_unused_vertex_output_rule() { return std::make_unique<UnusedVertexOutput>(); }
}  // namespace sc::lint
