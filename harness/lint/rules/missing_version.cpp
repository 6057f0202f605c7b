// missing-version: a shader without #version is GLSL 1.10 to a desktop driver (and ES 1.00
// to glslang's own default), so `in`/`out`/`layout` fail with errors that do not name the
// cause, and a core-profile context (macOS) refuses it. shadercheck checks such a file as
// 1.10, as drivers do, unless the project says otherwise (default-version in
// .shadercheck-lint.yaml, or --default-version); the finding says which. A `#version` with no
// number is reported too (drivers reject it; it is checked like a file without one). A UTF-8
// byte-order mark before #version is not this rule's: the directive is there, and the
// compile finding names the mark (compiler.cpp).
#include "core/rule_ids.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

std::string version_text(int v, const std::string& profile) {
  std::string s = std::to_string(v / 100) + "." + std::to_string(v % 100 / 10) + std::to_string(v % 10);
  return profile.empty() ? s : s + " " + profile;
}

// What the file is checked as, and where that comes from.
std::string checked_as(const Language& l) {
  if (l.default_from.empty())
    return "checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml "
           "or give --default-version to check it as another)";
  return "checked as GLSL " + version_text(l.default_version, l.default_profile) + " (default-version from " +
         l.default_from + ")";
}

// The directive to suggest: the configured default when there is one (the project said what
// its files are written for), else the lab's 3.30 core.
std::string suggested_directive(const Language& l) {
  if (l.default_from.empty()) return "#version 330 core";
  std::string s = "#version " + std::to_string(l.default_version);
  return l.default_profile.empty() ? s : s + " " + l.default_profile;
}

class MissingVersion : public Rule {
 public:
  const char* id() const override { return rule_id::kMissingVersion; }
  // A note: a file without #version is valid GLSL 1.10, and legacy code is written so.
  Severity default_severity() const override { return Severity::note; }
  const char* doc() const override { return "the shader has no #version directive (checked as GLSL 1.10, what drivers use)"; }
  const char* help() const override {
    return "Without #version a desktop driver compiles the shader as GLSL 1.10 and a core-profile context "
           "(macOS) rejects it, so in/out and layout fail with misleading errors. Start the file with the "
           "version it is written for, e.g. `#version 330 core`. shadercheck checks the file as GLSL 1.10, like "
           "the drivers, unless default-version in .shadercheck-lint.yaml or --default-version says otherwise.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    if (unit.scan.version != 0) return;
    const Language& l = unit.language;
    const std::string fix = "'" + suggested_directive(l) + "'";
    if (unit.scan.version_line != 0) {
      // `#version` alone (or `#version core`): the directive is there, its number is not.
      out.add(unit, unit.scan.version_line, version_column(unit),
              "#version has no version number: " + checked_as(l) + "; write the version the file is written for, "
              "e.g. " + fix);
      return;
    }
    out.add(unit, 1, 1, "no #version directive: " + checked_as(l) + "; start the file with the version it is written "
                        "for, e.g. " + fix);
  }

 private:
  static int version_column(const StageUnit& unit) {
    for (const glsl::Directive& d : unit.scan.lexed.directives)
      if (d.name == "version") return d.column;
    return 1;
  }
};

}  // namespace
std::unique_ptr<Rule> make_missing_version_rule() { return std::make_unique<MissingVersion>(); }
}  // namespace sc::lint
