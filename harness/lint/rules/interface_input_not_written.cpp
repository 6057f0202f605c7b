// interface-input-not-written: a fragment input the stage before it never writes. The
// usual cause is a name typo (vertex `out vec3 FragPos;`, fragment `in vec3 fragPos;`):
// glslang links it silently and Mesa only warns, then the input reads as undefined
// (zero on llvmpipe) and the lighting is silently wrong. Inputs meet outputs as GL matches
// them (lint/interface.h): by location from GLSL 4.10 on, by name otherwise; the stage before
// the fragment shader is the last of the program (a geometry shader when there is one).
#include "core/rule_ids.h"
#include "core/text_util.h"
#include "lint/ast_util.h"
#include "lint/interface.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

class InterfaceInputNotWritten : public Rule {
 public:
  const char* id() const override { return rule_id::kInterfaceInputNotWritten; }
  Severity default_severity() const override { return Severity::error; }
  const char* doc() const override { return "a fragment input that the vertex shader never writes (often a name typo: FragPos/fragPos)"; }
  const char* help() const override {
    return "The fragment shader reads an input that no output of the stage before it provides (the vertex "
           "shader, or the geometry shader when the program has one), or that stage declares the output but "
           "never assigns it. The value is undefined (zero on llvmpipe). Inputs and outputs match by exact name "
           "(by location from GLSL 4.10 on): check the spelling and assign the output in main().";
  }
  bool is_pair_rule() const override { return true; }
  void check_pair(const StageUnit& vs, const StageUnit& fs, Findings& out) const override {
    const TranslationUnit &v = *vs.ast(), &f = *fs.ast();
    GlobalUse vuse = global_use(v), fuse = global_use(f);
    const bool by_location = matches_by_location(vs, fs);
    const std::string producer = shader_name(vs);
    std::vector<std::string> outputs;
    for (const Symbol* o : v.globals)
      if (is_interface_output(*o) && !o->is_block()) outputs.push_back(o->name);
    // Files that share a stem but are not one program (a folder of independent tests): the
    // producer writes none of the inputs the fragment shader reads, and most of those have no
    // near name among its outputs either. What the linter cannot know is said as notes.
    bool unrelated = false;
    if (fs.program_by_stem) {
      int read = 0, matched = 0, near = 0;
      for (const Symbol* d : f.globals) {
        if (!is_interface_input(*d) || !fuse.read.count(d)) continue;
        ++read;
        if (d->is_block() ? (find_block(v, d->type.name, {Storage::out, Storage::varying}) ||
                             (by_location && block_meets_by_location(vs, *d)))
                          : output_for(vs, *d, by_location) != nullptr)
          ++matched;
        else if (!d->is_block() && !closest_match(d->name, outputs).empty())
          ++near;
      }
      bool writes_some = false;  // a producer without outputs is no sign of unrelated files
      for (const Symbol* o : v.globals) writes_some = writes_some || (is_interface_output(*o) && vuse.written.count(o));
      unrelated = writes_some && read > 0 && matched == 0 && near * 2 < read;
    }
    // A folder with a geometry or tessellation shader of another name beside the pair, which
    // writes an input the vertex shader does not (by name, or by location): that stage may sit
    // between these two (Mesa links such programs), so the linter cannot know.
    bool middle_elsewhere = false;
    if (fs.program_by_stem && !fs.middle_stage_elsewhere.empty())
      for (const Symbol* d : f.globals) {
        if (!is_interface_input(*d) || !fuse.read.count(d)) continue;
        const std::string name = d->is_block() ? d->type.name : d->name;
        for (const auto& [out_name, location] : fs.middle_outputs)
          if (out_name == name || (by_location && location >= 0 && location == d->qualifiers.location()))
            middle_elsewhere = true;
      }
    const std::string maybe_unrelated =
        unrelated ? "; the " + producer + " writes none of the fragment shader's inputs, so these files, paired by their "
                        "names, may not be one program (lint them one by one, or give the program)"
        : middle_elsewhere
            ? "; " + fs.middle_stage_elsewhere + " in this folder may sit between the two stages: give the program "
                  "(--vertex, --geometry or --tess-control/--tess-evaluation, --fragment) to check it"
            : "";
    unrelated = unrelated || middle_elsewhere;  // either way, what the linter cannot know is a note
    for (const Symbol* d : f.globals) {
      if (!is_interface_input(*d) || !fuse.read.count(d)) continue;  // inputs nobody reads are left alone (GL links them)
      if (d->is_block()) {
        // Blocks match by block name; the instance names may differ (vs_out / fs_in).
        // A geometry shader's layout(passthrough) input block (GL_NV_geometry_shader_passthrough)
        // is its output too: the hardware passes it on unchanged.
        const Symbol* through = find_block(v, d->type.name, {Storage::in});
        const bool passed_through = through && through->qualifiers.layout_id("passthrough");
        if (!passed_through && !find_block(v, d->type.name, {Storage::out, Storage::varying}) &&
            !(by_location && block_meets_by_location(vs, *d))) {
          out.add(fs, d->loc, "fragment input block '" + d->type.name + "' has no " + producer +
                                  " output block of that name" + maybe_unrelated, d->type.name);
          if (unrelated) out.demote_last_to_note();
        }
        continue;
      }
      const Symbol* vout = output_for(vs, *d, by_location);
      if (!vout) {
        std::string hint = closest_match(d->name, outputs);
        std::string where = by_location && d->qualifiers.location() >= 0
                                ? "no " + producer + " output has that name or location " +
                                      std::to_string(d->qualifiers.location())
                                : "no " + producer + " output has that name";
        out.add(fs, d->loc,
                "fragment input '" + d->name + "' is not written by the " + producer + " (" + where +
                    (hint.empty() ? std::string(")") : "); did you mean '" + hint + "'?") + maybe_unrelated,
                d->name);
        if (unrelated) out.demote_last_to_note();
        if (const Symbol* near = hint.empty() ? nullptr : find_global(v, hint, {Storage::out, Storage::varying}))
          out.note(vs, near->loc, producer + " output '" + hint + "' is declared here");
      } else if (!vuse.written.count(vout)) {
        out.add(vs, vout->loc,
                producer + " output '" + vout->name + "' is read by the fragment shader but the " + producer +
                    " never writes it",
                vout->name);
        out.note(fs, d->loc, "the fragment shader's input '" + d->name + "' is declared here");
      }
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_interface_input_not_written_rule() { return std::make_unique<InterfaceInputNotWritten>(); }
}  // namespace sc::lint
