// The linter on code it did not write (issue 19): stages from the file-name conventions of
// public code, programs linked the way GL links them (a geometry stage in between, location
// matching), what it cannot know said as a note, Vulkan GLSL said once, the version of a file
// without #version, lab rules only with cases, and a glslang crash that loses nothing.
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/glsl_lexer.h"
#include "lint/config.h"
#include "lint/cube_inputs.h"
#include "lint/lint.h"
#include "lint/stage.h"

namespace {

using namespace sc;
using namespace sc::lint;

LintOptions no_config() {
  LintOptions o;
  o.find_config = false;
  return o;
}

std::string dump(const LintResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += format(d) + "\n";
  return s;
}

int count_rule(const LintResult& r, const std::string& rule) {
  int n = 0;
  for (size_t i = 0; i < r.diagnostics.size(); ++i) n += !r.is_related(i) && r.diagnostics[i].rule == rule;
  return n;
}

// A fresh folder under the test's temporary directory.
std::string folder(const std::string& name) {
  std::string d = ::testing::TempDir() + "/program_test_" + name;
  std::string cmd = "rm -rf '" + d + "' && mkdir -p '" + d + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  return d;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

const char* const kVertex =
    "#version 330 core\nlayout (location = 0) in vec3 aPos;\nout vec3 color;\n"
    "void main() { color = aPos; gl_Position = vec4(aPos, 1.0); }\n";
const char* const kFragment =
    "#version 330 core\nin vec3 color;\nout vec4 FragColor;\nvoid main() { FragColor = vec4(color, 1.0); }\n";

TEST(Stages, TheConventionsOfPublicCode) {
  struct Case {
    const char* path;
    Stage stage;
    const char* stem;
  } cases[] = {
      {"a/phong.vert", Stage::vertex, "a/phong"},
      {"a/phong.frag", Stage::fragment, "a/phong"},
      {"a/phong.vs", Stage::vertex, "a/phong"},
      {"a/phong.fs", Stage::fragment, "a/phong"},
      {"a/phong.gs", Stage::geometry, "a/phong"},
      {"a/phong.vsh", Stage::vertex, "a/phong"},
      {"a/phong.fsh", Stage::fragment, "a/phong"},
      {"a/phong.geom", Stage::geometry, "a/phong"},
      {"a/phong.tesc", Stage::tess_control, "a/phong"},
      {"a/phong.tese", Stage::tess_evaluation, "a/phong"},
      {"a/phong.tcs", Stage::tess_control, "a/phong"},
      {"a/phong.tes", Stage::tess_evaluation, "a/phong"},
      {"a/phong.comp", Stage::compute, "a/phong"},
      {"a/phong.vert.glsl", Stage::vertex, "a/phong"},
      {"a/phong.frag.glsl", Stage::fragment, "a/phong"},
      {"a/phong.geom.glsl", Stage::geometry, "a/phong"},
      {"a/phong.vs.glsl", Stage::vertex, "a/phong"},
      {"a/Simple.vertexshader", Stage::vertex, "a/Simple"},
      {"a/Simple.fragmentshader", Stage::fragment, "a/Simple"},
      {"a/Simple.geometryshader", Stage::geometry, "a/Simple"},
      {"a/test_vs.glsl", Stage::vertex, "a/test"},
      {"a/test_fs.glsl", Stage::fragment, "a/test"},
      {"a/test_gs.glsl", Stage::geometry, "a/test"},
      {"a/test_vert.glsl", Stage::vertex, "a/test"},
      {"a/test_frag.glsl", Stage::fragment, "a/test"},
      {"a/x.glslv", Stage::vertex, "a/x"},
      {"a/x.glslf", Stage::fragment, "a/x"},
  };
  for (const Case& c : cases) {
    Stage s;
    ASSERT_TRUE(stage_from_path(c.path, s)) << c.path;
    EXPECT_EQ(s, c.stage) << c.path;
    EXPECT_EQ(stage_stem(c.path), c.stem) << c.path;
  }
  Stage s;
  EXPECT_FALSE(stage_from_path("a/common.glsl", s));
  EXPECT_FALSE(stage_from_path("a/.vert", s));
  EXPECT_FALSE(stage_from_path("a/notes.txt", s));
  EXPECT_TRUE(looks_like_shader("a/common.glsl"));
  EXPECT_FALSE(looks_like_shader("a/phong_vs.glsl"));
  for (const char* w : {"geometry", "geom", "gs", "tess-control", "tesc", "tess-evaluation", "tese", "compute"})
    EXPECT_TRUE(parse_stage(w, s)) << w;
}

TEST(Folders, UnderscoreNamesArePairedByStem) {
  std::string d = folder("anton");
  write(d + "/cube_vs.glsl", kVertex);
  write(d + "/cube_fs.glsl", "#version 330 core\nin vec3 colr;\nout vec4 FragColor;\nvoid main() { FragColor = vec4(colr, 1.0); }\n");
  Linter l(no_config());
  LintResult r = l.lint_paths({d});
  EXPECT_FALSE(r.setup_error) << dump(r);
  EXPECT_EQ(r.files, 2);
  // Linked as a pair: the typo is the interface rule's.
  EXPECT_EQ(count_rule(r, "interface-input-not-written"), 1) << dump(r);
}

TEST(Folders, ShadersWithoutAStageInTheirNamesAreAMistakeNotACleanResult) {
  std::string d = folder("unstaged");
  write(d + "/a.glsl", kVertex);
  write(d + "/b.glsl", kFragment);
  Linter l(no_config());
  LintResult r = l.lint_paths({d});
  EXPECT_TRUE(r.setup_error);
  ASSERT_EQ(r.diagnostics.size(), 1u) << dump(r);
  EXPECT_EQ(r.diagnostics[0].rule, "stage");
  EXPECT_NE(r.diagnostics[0].message.find("2 .glsl files"), std::string::npos) << dump(r);
  std::string empty = folder("empty");
  LintResult e = l.lint_paths({empty});
  EXPECT_TRUE(e.setup_error);
  ASSERT_EQ(e.diagnostics.size(), 1u) << dump(e);
  EXPECT_EQ(e.diagnostics[0].rule, "io");
  // A .glsl include beside staged shaders is just an include.
  std::string mixed = folder("mixed");
  write(mixed + "/common.glsl", "float two() { return 2.0; }\n");
  write(mixed + "/p.vert", kVertex);
  write(mixed + "/p.frag", kFragment);
  LintResult m = l.lint_paths({mixed});
  EXPECT_FALSE(m.setup_error) << dump(m);
  EXPECT_TRUE(m.diagnostics.empty()) << dump(m);
}

TEST(Programs, AGeometryStageOfTheSameStemIsPartOfTheProgram) {
  std::string d = folder("geometry");
  write(d + "/p.vert",
        "#version 330 core\nlayout (location = 0) in vec3 aPos;\nout vec3 vNormal;\n"
        "void main() { vNormal = aPos; gl_Position = vec4(aPos, 1.0); }\n");
  write(d + "/p.geom",
        "#version 330 core\nlayout (triangles) in;\nlayout (triangle_strip, max_vertices = 3) out;\n"
        "in vec3 vNormal[];\nout vec3 gColor;\n"
        "void main() { for (int i = 0; i < 3; ++i) { gColor = vNormal[i]; gl_Position = gl_in[i].gl_Position; "
        "EmitVertex(); } EndPrimitive(); }\n");
  write(d + "/p.frag", "#version 330 core\nin vec3 gColor;\nout vec4 c;\nvoid main() { c = vec4(gColor, 1.0); }\n");
  Linter l(no_config());
  LintResult r = l.lint_paths({d});
  EXPECT_FALSE(r.setup_error) << dump(r);
  EXPECT_EQ(r.files, 3);
  EXPECT_TRUE(r.diagnostics.empty()) << dump(r);
  // The same through the API, in any order.
  LintResult p = l.lint_program({{Stage::fragment, d + "/p.frag"}, {Stage::geometry, d + "/p.geom"},
                                 {Stage::vertex, d + "/p.vert"}});
  EXPECT_TRUE(p.diagnostics.empty()) << dump(p);
  // Without the geometry shader the pair does not fit: the linter says so where it is.
  LintResult pair = l.lint_pair(d + "/p.vert", d + "/p.frag");
  EXPECT_EQ(count_rule(pair, "interface-input-not-written"), 1) << dump(pair);
}

TEST(Programs, AFileWithoutMainIsPartOfAStage) {
  std::string d = folder("nomain");
  write(d + "/lib.frag", "#version 330 core\nuniform vec3 lightColor;\nvec3 light() { return lightColor; }\n");
  Linter l(no_config());
  LintResult r = l.lint_paths({d});
  EXPECT_EQ(count_rule(r, "unused-uniform"), 0) << dump(r);
  ASSERT_EQ(count_rule(r, "program"), 1) << dump(r);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::note);
  EXPECT_NE(r.diagnostics[0].message.find("no main() in this file"), std::string::npos);
}

TEST(Vulkan, VulkanGlslIsSaidOnceAndCheckedWithTheVulkanTarget) {
  std::string d = folder("vulkan");
  const std::string shader =
      "#version 450\nlayout(push_constant) uniform PC { mat4 mvp; } pc;\nlayout(location = 0) in vec3 inPos;\n"
      "layout(location = 0) out vec3 outColor;\nvoid main() { outColor = inPos; gl_Position = pc.mvp * vec4(inPos, 1.0) "
      "+ vec4(float(gl_VertexIndex)); }\n";
  write(d + "/v.vert", shader);
  Linter gl(no_config());
  LintResult r = gl.lint_file(d + "/v.vert");
  ASSERT_EQ(r.diagnostics.size(), 1u) << dump(r);
  EXPECT_EQ(r.diagnostics[0].rule, "target");
  EXPECT_EQ(r.diagnostics[0].severity, Severity::warning);
  EXPECT_EQ(r.diagnostics[0].line, 1);
  EXPECT_NE(r.diagnostics[0].message.find("--target vulkan"), std::string::npos);
  LintOptions o = no_config();
  o.vulkan = true;
  Linter vk(o);
  LintResult v = vk.lint_file(d + "/v.vert");
  EXPECT_TRUE(v.diagnostics.empty()) << dump(v);
  write(d + "/bad.vert", "#version 450\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = vec4(q, 1.0); }\n");
  LintResult bad = vk.lint_file(d + "/bad.vert");
  EXPECT_GE(count_rule(bad, "compile"), 1) << dump(bad);
  EXPECT_EQ(count_rule(bad, "target"), 0) << dump(bad);
}

// A file linted with no configuration file and --default-version VERSION PROFILE.
LintResult lint_with_default(const std::string& path, int version, const char* profile) {
  LintOptions o = no_config();
  o.default_version = version;
  o.default_profile = profile;
  return Linter(o).lint_file(path);
}

TEST(Versions, AFileWithoutVersionIs110UnlessConfigured) {
  std::string d = folder("noversion");
  // Written for 3.30 but without #version: as GLSL 1.10, `in`/`out` at file scope do not compile.
  write(d + "/m.frag", "in vec3 n;\nout vec4 c;\nvoid main() { c = vec4(n, 1.0); }\n");
  Linter l(no_config());
  LintResult r = l.lint_file(d + "/m.frag");
  EXPECT_GE(count_rule(r, "compile"), 1) << dump(r);
  ASSERT_EQ(count_rule(r, "missing-version"), 1) << dump(r);
  write(d + "/.shadercheck-lint.yaml", "default-version: 330 core\n");
  Linter configured;  // finds the config beside the shader
  LintResult c = configured.lint_file(d + "/m.frag");
  EXPECT_EQ(count_rule(c, "compile"), 0) << dump(c);
  ASSERT_EQ(count_rule(c, "missing-version"), 1) << dump(c);
  EXPECT_NE(c.diagnostics[0].message.find("checked as GLSL 3.30 core (default-version from "), std::string::npos)
      << dump(c);
  LintResult k = lint_with_default(d + "/m.frag", 330, "core");
  EXPECT_EQ(count_rule(k, "compile"), 0) << dump(k);
  EXPECT_NE(k.diagnostics[0].message.find("(default-version from --default-version)"), std::string::npos) << dump(k);
  write(d + "/.shadercheck-lint.yaml", "default-version: 335\n");
  Linter bad;
  LintResult b = bad.lint_file(d + "/m.frag");
  EXPECT_TRUE(b.setup_error);
  EXPECT_EQ(count_rule(b, "config-value"), 1) << dump(b);
}

// missing-version suggests the directive the project configured, not the lab's 3.30 core.
TEST(Versions, MissingVersionSuggestsTheConfiguredDefault) {
  std::string d = folder("noversion-es");
  write(d + "/m.frag", "precision mediump float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  LintResult r = lint_with_default(d + "/m.frag", 300, "es");
  ASSERT_EQ(count_rule(r, "missing-version"), 1) << dump(r);
  for (const auto& f : r.diagnostics) {
    if (f.rule == "missing-version") {
      EXPECT_EQ(f.message, "no #version directive: checked as GLSL 3.00 es (default-version from --default-version); "
                           "start the file with the version it is written for, e.g. '#version 300 es'");
    }
    // glslang checks an ES 3.00 file only with the directive: its reasons (glslang's lines
    // "#version: ...", without a line number) are kept, not "glslang rejected the shader".
    if (f.rule == "compile") {
      EXPECT_EQ(f.message.find("glslang rejected"), std::string::npos) << dump(r);
    }
  }
  EXPECT_GE(count_rule(r, "compile"), 1) << dump(r);
}

TEST(Config, DuplicateKeysAndAliasBombsAreLocatedErrors) {
  std::string d = folder("config");
  write(d + "/dup.yaml", "rules:\n  float-equality: off\n  float-equality: error\n");
  LintConfig c;
  Diagnostics ds;
  EXPECT_FALSE(load_config(d + "/dup.yaml", c, ds));
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].rule, "config-duplicate");
  EXPECT_EQ(ds[0].line, 3);
  write(d + "/bomb.yaml",
        "a: &a [x, x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
        "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
        "e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\nf: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n"
        "rules: {g: [*f, *f, *f]}\n");
  ds.clear();
  EXPECT_FALSE(load_config(d + "/bomb.yaml", c, ds));
  ASSERT_FALSE(ds.empty());
  EXPECT_EQ(ds[0].rule, "config-invalid");
  write(d + "/notyaml.yaml", "rules: [\n");
  ds.clear();
  EXPECT_FALSE(load_config(d + "/notyaml.yaml", c, ds));
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].rule, "config-syntax");
  EXPECT_GT(ds[0].line, 0);
}

TEST(LabRules, VertexInputLocationRunsOnlyWithCases) {
  const std::string dir = std::string(LINT_TEST_SHADERS) + "/vertex-input-location";
  Linter l(no_config());
  LintResult alone = l.lint_pair(dir + "/fires.vert", dir + "/fires.frag");
  EXPECT_EQ(count_rule(alone, "vertex-input-location"), 0) << dump(alone);
  LintResult file = l.lint_file(dir + "/silent_without_cases.vert");
  EXPECT_EQ(count_rule(file, "vertex-input-location"), 0) << dump(file);
  LintResult cases = l.lint_cases({dir + "/fires.yaml"});
  EXPECT_EQ(count_rule(cases, "vertex-input-location"), 2) << dump(cases);
  LintOptions o = no_config();
  o.lab_rules = true;
  Linter lab(o);
  LintResult on = lab.lint_pair(dir + "/fires.vert", dir + "/fires.frag");
  EXPECT_EQ(count_rule(on, "vertex-input-location"), 2) << dump(on);
}

// Texture coordinates from positions are a technique of their own outside the lab (triplanar,
// screen-space): texture-coordinates judges a pair against the cube only where it is drawn on it.
TEST(LabRules, TextureCoordinatesRunsOnlyWithCases) {
  const std::string dir = std::string(LINT_TEST_SHADERS) + "/texture-coordinates";
  Linter l(no_config());
  LintResult alone = l.lint_pair(dir + "/fires.vert", dir + "/fires.frag");
  EXPECT_EQ(count_rule(alone, "texture-coordinates"), 0) << dump(alone);
  LintResult file = l.lint_file(dir + "/silent_without_cases.frag");
  EXPECT_EQ(count_rule(file, "texture-coordinates"), 0) << dump(file);
  LintResult cases = l.lint_cases({dir + "/fires.yaml"});
  EXPECT_EQ(count_rule(cases, "texture-coordinates"), 2) << dump(cases);
}

TEST(LabRules, RunAndGradeGetTheRulesOwnWords) {
  const std::string dir = std::string(LINT_TEST_SHADERS) + "/vertex-input-location";
  std::string text;
  {
    std::ifstream in(dir + "/fires.vert");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  Diagnostics from_text = check_cube_inputs("fires.vert", text);
  LintOptions o = no_config();
  o.lab_rules = true;
  Linter lab(o);
  LintResult rule = lab.lint_pair(dir + "/fires.vert", dir + "/fires.frag");
  ASSERT_EQ(from_text.size(), 2u);
  size_t k = 0;
  for (const Diagnostic& d : rule.diagnostics) {
    if (d.rule != "vertex-input-location") continue;
    ASSERT_LT(k, from_text.size());
    EXPECT_EQ(d.message, from_text[k].message);
    EXPECT_EQ(d.line, from_text[k].line);
    EXPECT_EQ(d.column, from_text[k].column);
    ++k;
  }
  EXPECT_EQ(k, 2u);
  EXPECT_TRUE(check_cube_inputs("x.vert", "#version 330 core\nlayout(location = 9) in vec3 p;\nvoid main() {}\n").empty());
}

// One name classifier for vertex-input-location and texture-coordinates: whole parts of the
// name, the last one that says anything deciding.
TEST(LabRules, InputNamesAreReadByTheirParts) {
  EXPECT_EQ(name_parts("aNormalMapTexCoords"), (std::vector<std::string>{"a", "normal", "map", "tex", "coords"}));
  EXPECT_EQ(name_parts("in_texcoord0"), (std::vector<std::string>{"in", "texcoord", "0"}));
  EXPECT_EQ(name_parts("inUV"), (std::vector<std::string>{"in", "uv"}));
  EXPECT_EQ(name_parts("UVCoords"), (std::vector<std::string>{"uv", "coords"}));
  EXPECT_EQ(name_parts("aUVs"), (std::vector<std::string>{"a", "uvs"}));
  EXPECT_EQ(name_parts("TEXCOORD1"), (std::vector<std::string>{"texcoord", "1"}));
  auto named = [](const char* n) -> std::string {
    const sc::CubeAttribute* a = named_cube_attribute(n);
    return a ? a->name : "";
  };
  for (const char* n : {"aPos", "inPosition", "a_position", "POSITION", "vertexPosition", "vertexposition",
                        "Position_VS_in", "position_in_view", "pos_eye", "vertexPosition_modelspace"})
    EXPECT_EQ(named(n), "aPos") << n;
  for (const char* n : {"aNormal", "vertexNormal", "in_normal", "aNorm", "normalIn"}) EXPECT_EQ(named(n), "aNormal") << n;
  for (const char* n : {"aTexCoords", "aTexCoord", "in_texcoord", "TEXCOORD0", "aUV", "aTex", "inUV", "uv0", "aUVs",
                        "aNormalMapTexCoords", "vertexUV", "TexCoord_VS_in", "texture_coordinates"})
    EXPECT_EQ(named(n), "aTexCoords") << n;
  for (const char* n : {"aExposure", "aComposite", "aColor", "aVertex", "vertexColor", "aTexIndex", "aNormalMap", "apos"})
    EXPECT_EQ(named(n), "") << n;
}

TEST(Isolation, AGlslangCrashLosesNothing) {
  // glslang 12 segfaults on an atomic function given an r-value (glslang's Test/spv.atomicRvalue.error.vert;
  // this is our own reproduction). Whatever glslang does with it, the run goes on.
  std::string d = folder("crash");
  write(d + "/crash.vert", "#version 440\nvoid main()\n{\n    uint n = 1u;\n    atomicAdd(n + 1u, 0u);\n}\n");
  write(d + "/fine.frag", "#version 330 core\nout vec4 c;\nuniform float x;\nvoid main() { c = vec4(length(vec2(x)) == 1.0); }\n");
  Linter l(no_config());
  LintResult r = l.lint_paths({d});
  EXPECT_EQ(r.files, 2);
  EXPECT_GE(count_rule(r, "compile"), 1) << dump(r);
  EXPECT_EQ(count_rule(r, "float-equality"), 1) << dump(r);  // the other file's findings are all there
  for (const Diagnostic& x : r.diagnostics)
    if (x.rule == "compile") {
      EXPECT_NE(x.file.find("crash.vert"), std::string::npos) << format(x);
    }
}

TEST(FindDeclaration, WithAQualifierOnTheSameLine) {
  int line = 0, col = 0;
  const std::string src = "vec3 lightPos;\nuniform vec3 other;\nuniform vec3 lightPos;\n";
  ASSERT_TRUE(glsl::find_declaration(src, "lightPos", line, col, "uniform"));
  EXPECT_EQ(line, 3);
  EXPECT_EQ(col, 14);
  EXPECT_FALSE(glsl::find_declaration("in vec3 x;\n", "x", line, col, "uniform"));
  EXPECT_FALSE(glsl::find_declaration("// uniform vec3 y;\n", "y", line, col, "uniform"));
}

}  // namespace
