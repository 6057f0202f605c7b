// deprecated-builtin: names removed from the core profile, in a shader checked as core
// (GLSL 1.40 and later without `compatibility`, ES 3.00 and later). glslang 12 and Mesa accept
// gl_FragColor and texture2D in 330 core; macOS core contexts and 420+ reject them. A file
// without #version is GLSL 1.10 (missing-version), where none of them is deprecated. The old
// texture functions count only as calls: `uniform texture2D t;` is Vulkan's separate texture type.
//
// The rule reads the preprocessed tokens (the front end's preprocessor): code in a dead
// #if group is not compiled, a name the file #defines (`#define texture2D texture`, three.js's
// `#define gl_FragColor pc_fragColor`) is not the built-in, and a removed name that a macro's
// body brings in is reported where the macro is used.
#include <string>

#include "core/rule_ids.h"
#include "lint/frontend/preprocessor.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

struct Replacement {
  const char* name;
  bool function;  // a built-in function: only a call counts
  const char* vertex_fix;
  const char* fragment_fix;
};

// Every built-in function GLSL 1.30 deprecated and 1.40 removed from the core profile (the
// texture lookups named by sampler type, and ftransform), the removed fragment outputs and
// the 1.10 interface words. ES 3.00 removed the same (ES 1.00 had the 2D and cube lookups).
const Replacement kRemoved[] = {
    {"gl_FragColor", false, "", "declare 'out vec4 FragColor;' and write that"},
    {"gl_FragData", false, "", "declare 'layout(location = N) out vec4 ...;' outputs"},
    {"texture1D", true, "use texture()", "use texture()"},
    {"texture1DProj", true, "use textureProj()", "use textureProj()"},
    {"texture1DLod", true, "use textureLod()", "use textureLod()"},
    {"texture1DProjLod", true, "use textureProjLod()", "use textureProjLod()"},
    {"texture2D", true, "use texture()", "use texture()"},
    {"texture2DProj", true, "use textureProj()", "use textureProj()"},
    {"texture2DLod", true, "use textureLod()", "use textureLod()"},
    {"texture2DProjLod", true, "use textureProjLod()", "use textureProjLod()"},
    {"texture3D", true, "use texture()", "use texture()"},
    {"texture3DProj", true, "use textureProj()", "use textureProj()"},
    {"texture3DLod", true, "use textureLod()", "use textureLod()"},
    {"texture3DProjLod", true, "use textureProjLod()", "use textureProjLod()"},
    {"textureCube", true, "use texture()", "use texture()"},
    {"textureCubeLod", true, "use textureLod()", "use textureLod()"},
    {"shadow1D", true, "use texture()", "use texture()"},
    {"shadow1DProj", true, "use textureProj()", "use textureProj()"},
    {"shadow1DLod", true, "use textureLod()", "use textureLod()"},
    {"shadow1DProjLod", true, "use textureProjLod()", "use textureProjLod()"},
    {"shadow2D", true, "use texture()", "use texture()"},
    {"shadow2DProj", true, "use textureProj()", "use textureProj()"},
    {"shadow2DLod", true, "use textureLod()", "use textureLod()"},
    {"shadow2DProjLod", true, "use textureProjLod()", "use textureProjLod()"},
    {"ftransform", true, "multiply the position input by your own matrix uniform (mvp * vec4(position, 1.0))", ""},
    {"attribute", false, "use 'in'", "use 'in'"},
    {"varying", false, "use 'out'", "use 'in'"},
};

const Replacement* removed(const std::string& name) {
  for (const auto& r : kRemoved)
    if (name == r.name) return &r;
  return nullptr;
}

// "the core profile", or "GLSL ES 3.00" (ES has no core profile).
std::string language_left(int version, const std::string& profile) {
  if (profile != "es") return "the core profile";
  return "GLSL ES " + std::to_string(version / 100) + "." + std::to_string(version % 100 / 10) +
         std::to_string(version % 10);
}

class DeprecatedBuiltin : public Rule {
 public:
  const char* id() const override { return rule_id::kDeprecatedBuiltin; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override {
    return "gl_FragColor, gl_FragData, texture2D, attribute or varying in a core-profile shader";
  }
  const char* help() const override {
    return "These names were removed from the core profile (GLSL 1.40+ and ES 3.00). Some drivers still accept "
           "them in 330 core, but macOS core contexts and GLSL 4.20 core reject them. Use an `out vec4` output, "
           "texture(), and in/out instead of attribute/varying.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    if (!unit.syntax) return;
    const int v = unit.syntax->checked_version;
    const std::string& p = unit.syntax->checked_profile;
    bool core = p == "es" ? v >= 300 : (p != "compatibility" && v >= 140);
    if (!core) return;
    // The code the compiler sees: active #if groups, macros expanded.
    const std::vector<glsl::Token> toks = preprocess(unit.scan.lexed, v, p).tokens;
    for (size_t i = 0; i < toks.size(); ++i) {
      const glsl::Token& t = toks[i];
      if (t.kind != glsl::TokenKind::identifier) continue;
      const Replacement* r = removed(t.text);
      if (!r) continue;
      if (r->function && !(i + 1 < toks.size() && toks[i + 1].text == "(")) continue;
      const char* fix = unit.stage == Stage::vertex ? r->vertex_fix : r->fragment_fix;
      std::string msg = "'" + t.text + "'" + from_macro(unit, t) + " is not part of " + language_left(v, p);
      if (*fix) msg += std::string(": ") + fix;
      out.add(unit, t.line, t.column, msg, t.text);
    }
  }

 private:
  // " (from the macro 'SAMPLE')" for a token a macro's body produced: it carries the position
  // of the macro's name, whose spelling differs from the token's.
  static std::string from_macro(const StageUnit& unit, const glsl::Token& t) {
    const std::string& text = unit.source.text;
    if (t.end <= t.begin || t.end > text.size()) return "";
    std::string spelled = text.substr(t.begin, t.end - t.begin);
    return spelled == t.text ? "" : " (from the macro '" + spelled + "')";
  }
};

}  // namespace
std::unique_ptr<Rule> make_deprecated_builtin_rule() { return std::make_unique<DeprecatedBuiltin>(); }
}  // namespace sc::lint
