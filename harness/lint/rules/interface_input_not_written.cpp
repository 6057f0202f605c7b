// interface-input-not-written: a fragment input the vertex shader never writes. The
// usual cause is a name typo (vertex `out vec3 FragPos;`, fragment `in vec3 fragPos;`):
// glslang links it silently and Mesa only warns, then the input reads as undefined
// (zero on llvmpipe) and the lighting is silently wrong.
#include "core/text_util.h"
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

bool is_input(const Declaration& d) { return d.storage == "in" || d.storage == "varying"; }
bool is_output(const Declaration& d) { return d.storage == "out" || d.storage == "varying"; }

class InterfaceInputNotWritten : public Rule {
 public:
  const char* id() const override { return "interface-input-not-written"; }
  Severity default_severity() const override { return Severity::error; }
  const char* doc() const override { return "a fragment input that the vertex shader never writes (often a name typo: FragPos/fragPos)"; }
  const char* help() const override {
    return "The fragment shader reads an input that no vertex output of the same name provides, or the vertex "
           "shader declares the output but never assigns it. The value is undefined (zero on llvmpipe). Inputs "
           "and outputs match by exact name: check the spelling and assign the output in the vertex main().";
  }
  void check_pair(const StageUnit& vs, const StageUnit& fs, Findings& out) const override {
    GlobalUse vuse = global_use(vs.root()), fuse = global_use(fs.root());
    std::vector<std::string> outputs;
    for (const auto& d : vs.scan.declarations)
      if (is_output(d) && !d.is_block) outputs.push_back(d.name);
    for (const auto& d : fs.scan.declarations) {
      if (is_input(d) && d.is_block && fuse.read.count(d.name)) {
        // Blocks match by block name; the instance names may differ (vs_out / fs_in).
        bool found = false;
        for (const auto& v : vs.scan.declarations) found = found || (is_output(v) && v.is_block && v.type == d.type);
        if (!found)
          out.add(fs, d.line, d.column,
                  "fragment input block '" + d.type + "' has no vertex output block of that name");
        continue;
      }
      if (!is_input(d) || d.is_block || !fuse.read.count(d.name)) continue;
      const Declaration* vout = nullptr;
      for (const auto& v : vs.scan.declarations)
        if (is_output(v) && !v.is_block && v.name == d.name) vout = &v;
      if (!vout) {
        std::string hint = closest_match(d.name, outputs);
        out.add(fs, d.line, d.column,
                "fragment input '" + d.name + "' is not written by the vertex shader (no vertex output has that "
                "name" + (hint.empty() ? std::string(")") : "); did you mean '" + hint + "'?"));
      } else if (!vuse.written.count(d.name)) {
        out.add(vs, vout->line, vout->column,
                "vertex output '" + d.name + "' is read by the fragment shader but the vertex shader never writes it");
      }
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_interface_input_not_written_rule() { return std::make_unique<InterfaceInputNotWritten>(); }
}  // namespace sc::lint
