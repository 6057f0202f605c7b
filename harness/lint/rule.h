// The rule interface. A rule is one class in one file under lint/rules/, with a
// stable kebab-case id, a default severity and a one-line doc, listed once in
// rule_registry.cpp. Rules see each stage (tokens, and the syntax tree of
// lint/frontend when the front end parsed the whole stage) and, when a vertex and a
// fragment shader are linted together, the pair; the binding rules see a case
// file's uniform values next to the program's uniforms. Rules never print: they add
// findings, and the driver applies the configured severity, suppressions and output
// format.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "cases/case_spec.h"
#include "core/diagnostic.h"
#include "lint/frontend/ast.h"
#include "lint/source.h"
#include "lint/stage.h"
#include "core/glsl_type.h"
#include "render/binding_plan.h"

namespace sc::lint {

// What a shader is checked as, beyond what its own text says.
struct Language {
  bool vulkan = false;            // --target vulkan: Vulkan GLSL (glslang's SPIR-V rules)
  int default_version = 110;      // a file without #version: what desktop drivers compile it as ...
  std::string default_profile;    // ... unless configured
  std::string default_from;       // where a configured default comes from ("--default-version", a config file)
};

// One shader stage, read, scanned, parsed by the front end and compiled by glslang.
struct StageUnit {
  Stage stage = Stage::vertex;
  std::string path;                          // as the user gave it
  SourceText source;                         // expanded text + line map
  ScannedSource scan;                        // tokens, comments, #version
  std::unique_ptr<SyntaxTree> syntax;        // the front end's tree of source.text
  bool compiled = false;                     // glslang accepted the stage
  bool beyond_limits = false;                // too deep or too large for glslang: not given to it
  bool vulkan_only = false;                  // glslang rejects it as OpenGL GLSL but accepts it as Vulkan GLSL
  Diagnostics compiler;                      // glslang's messages, on the user's lines
  Language language;
  // The stages of the program it is linked in (pipeline order, itself included); empty when
  // it is linted alone, so nothing is known of the other stages.
  std::vector<const StageUnit*> program;
  bool program_by_stem = false;  // the program was put together from file names, not given as one
  // By stem, in a folder that also holds geometry or tessellation shaders of other names:
  // the outputs of the last such stage before the fragment shader (name, location or -1)
  // and its file name ("displacement.tese"). Such a stage may sit between this program's.
  std::string middle_stage_elsewhere;
  std::vector<std::pair<std::string, int>> middle_outputs;

  // The syntax tree when the front end parsed the whole stage (no syntax error), else
  // null: rules that reason about the whole stage must not run on part of it.
  const TranslationUnit* ast() const { return syntax && syntax->complete ? &syntax->unit : nullptr; }
  // The tree defines main(): the file is a whole stage, not one of several shader objects
  // linked into one stage (a library of functions), whose uses the linter cannot see.
  bool has_main() const;
};

// A uniform the linked program reports as active (glslang reflection).
struct ReflectedUniform {
  std::string name;   // "material.ambient", "weights[0]"
  glsl::Type type;
  int array_size = 1;
  std::string block;  // a uniform block's member: the block ("Lights"); "" in the default block
};

// What the binding rules check: one object of one case against the pair it draws with.
// `plan` is what run makes of the object's values (render/binding_plan.h): the rules report
// from it rather than matching names themselves, so lint and run agree on every value.
struct BindingContext {
  const StageUnit* vertex = nullptr;
  const StageUnit* fragment = nullptr;
  std::vector<ActiveUniform> uniforms;          // the pair's active uniforms a case can bind (GL's view)
  std::vector<ReflectedUniform> block_members;  // active members of uniform blocks: filled from buffers
  std::string case_file;
  std::string drawn_by;                         // "case c.yaml", "object 'lamp' of case c.yaml"
  const std::vector<UniformValue>* values = nullptr;
  BindingPlan plan;                             // one outcome per value and per active uniform
};

// One finding of a rule: the diagnostic, the symbol it is about (with the rule and the
// location, what makes two findings the same one), and related locations as notes
// ("the vertex output is declared here"), shown after it and in SARIF as relatedLocations.
struct Finding {
  Diagnostic diagnostic;
  std::string symbol;
  Diagnostics notes;
};
using FindingList = std::vector<Finding>;

class Rule;

// Where a rule puts its findings. Locations are in the unit's expanded text and are
// mapped back to the file and line they came from (through #include).
class Findings {
 public:
  Findings(const Rule& rule, FindingList& out) : rule_(rule), out_(out) {}
  void add(const StageUnit& unit, int expanded_line, int column, const std::string& message,
           const std::string& symbol = "");
  void add(const StageUnit& unit, Loc at, const std::string& message, const std::string& symbol = "") {
    add(unit, at.line, at.column, message, symbol);
  }
  void add_in_file(const std::string& file, int line, int column, const std::string& message,
                   const std::string& symbol = "");
  // A related location of the finding added last.
  void note(const StageUnit& unit, Loc at, const std::string& message);
  // The finding added last is a note, whatever the rule's severity: what it says may not hold
  // for the program (a uniform not used in this stage, when the other stages are unknown).
  void demote_last_to_note();

 private:
  const Rule& rule_;
  FindingList& out_;
};

class Rule {
 public:
  virtual ~Rule() = default;
  virtual const char* id() const = 0;
  virtual Severity default_severity() const = 0;
  virtual const char* doc() const = 0;        // one line, for --list-rules, the README and SARIF
  virtual const char* help() const { return doc(); }  // a longer explanation with the fix (SARIF help)

  // Called for every stage; `unit.ast()` is null when the front end could not parse all of it.
  virtual void check_stage(const StageUnit& unit, Findings& out) const {}
  // True for rules whose check_stage needs the program's other stages too (unused-uniform):
  // the driver skips them, with a note, when one of those trees is incomplete or has no main().
  virtual bool needs_partner() const { return false; }
  // Called once per program whose stages the front end all parsed completely, after
  // check_stage: `producer` is the stage whose outputs the fragment shader reads (the last
  // one before it: the vertex, tessellation evaluation or geometry shader).
  virtual void check_pair(const StageUnit& producer, const StageUnit& fragment, Findings& out) const {}
  // True for rules that implement check_pair (for the note that says they were skipped).
  virtual bool is_pair_rule() const { return false; }
  // True for rules that judge a shader against the lab's cube (vertex-input-location): they run
  // only where the shader is checked with cases (run, grade, lint --cases), not on any file.
  virtual bool is_lab_rule() const { return false; }
  // Called per case object drawn with a pair (--cases).
  virtual void check_bindings(const BindingContext& ctx, Findings& out) const {}
};

}  // namespace sc::lint
