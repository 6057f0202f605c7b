// The rule interface. A rule is one class in one file under lint/rules/, with a
// stable kebab-case id, a default severity and a one-line doc, listed once in
// rule_registry.cpp. Rules see compiled stages (glslang AST + token scan) and,
// when a vertex and a fragment shader are linted together, the pair; the
// binding rules see a case file's uniform values next to the program's uniforms.
// Rules never print: they add findings, and the driver applies the configured
// severity, suppressions and output format.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <glslang/Public/ShaderLang.h>

#include "cases/case_spec.h"
#include "core/diagnostic.h"
#include "lint/source.h"
#include "lint/stage.h"
#include "render/glsl_type.h"

class TIntermNode;

namespace sc::lint {

// One shader stage, read, scanned and compiled.
struct StageUnit {
  Stage stage = Stage::vertex;
  std::string path;                        // as the user gave it
  SourceText source;                       // expanded text + line map
  ScannedSource scan;                      // tokens, comments, #version, declarations
  std::unique_ptr<glslang::TShader> shader;
  bool parsed = false;                     // glslang accepted it: the AST is complete
  Diagnostics compiler;                    // glslang's messages, on the user's lines
  const StageUnit* partner = nullptr;      // the other stage when linted as a pair

  TIntermNode* root() const;               // null unless parsed
};

// The column of the last token `word` on expanded line `line` at or before `column`
// (any on the line when none is before it), else `column`. AST locations point at a
// call's closing parenthesis; findings read better at the function's name.
int token_column(const StageUnit& unit, int line, int column, const std::string& word);

// A uniform the linked program reports as active (glslang reflection).
struct ReflectedUniform {
  std::string name;   // "material.ambient", "weights[0]"
  GlslType type;
  int array_size = 1;
};

// What the binding rules check: one object of one case against the pair it draws with.
struct BindingContext {
  const StageUnit* vertex = nullptr;
  const StageUnit* fragment = nullptr;
  std::vector<ReflectedUniform> uniforms;  // active uniforms of the linked pair
  std::string case_file;
  const std::vector<UniformValue>* values = nullptr;
  std::vector<std::string> builtin_names;  // uniforms shadercheck sets itself (model, view, ...)
};

class Rule;

// Where a rule puts its findings. Locations are in the unit's expanded text and are
// mapped back to the file and line they came from (through #include).
class Findings {
 public:
  Findings(const Rule& rule, Diagnostics& out) : rule_(rule), out_(out) {}
  void add(const StageUnit& unit, int expanded_line, int column, const std::string& message);
  void add_in_file(const std::string& file, int line, int column, const std::string& message);

 private:
  const Rule& rule_;
  Diagnostics& out_;
};

class Rule {
 public:
  virtual ~Rule() = default;
  virtual const char* id() const = 0;
  virtual Severity default_severity() const = 0;
  virtual const char* doc() const = 0;        // one line, for --list-rules, the README and SARIF
  virtual const char* help() const { return doc(); }  // a longer explanation with the fix (SARIF help)

  // Called for every stage; `unit.parsed` tells whether the AST is available.
  virtual void check_stage(const StageUnit& unit, Findings& out) const {}
  // Called once per linked pair (both stages parsed), after check_stage.
  virtual void check_pair(const StageUnit& vertex, const StageUnit& fragment, Findings& out) const {}
  // Called per case object drawn with a pair (--cases).
  virtual void check_bindings(const BindingContext& ctx, Findings& out) const {}
};

}  // namespace sc::lint
