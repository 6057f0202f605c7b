// Case files -> CaseSpec: every error kind with its position and key path, and the
// shapes of valid values (load_case_text; find_case_files: find_case_files_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cases/case_loader.h"
#include "test_util.h"

namespace fs = std::filesystem;
using namespace sc;
using sc_test::dump;
using sc_test::TempDir;

namespace {

// Line 1 of most cases below; paths are relative to the case file in cases/.
const std::string kShaders = "shaders: {vertex: ../shaders/a.vert, fragment: ../shaders/a.frag}\n";

class CaseLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    vert_ = dir_.write("shaders/a.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n");
    frag_ = dir_.write("shaders/a.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    dir_.write("shaders/b.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n");
    fs::create_directories(dir_.path() / "cases");
    case_path_ = dir_.str("cases/my-case.yaml");
  }

  CaseLoad load(const std::string& text) { return load_case_text(text, case_path_); }

  // The case must fail with exactly one error, of `rule`, at line:column, whose
  // message starts with `key_path` + ":" and contains `fragment`.
  void expect_one_error(const std::string& text, const std::string& rule, int line, int column,
                        const std::string& key_path, const std::string& fragment = "") {
    SCOPED_TRACE("case text:\n" + text);
    CaseLoad r = load(text);
    EXPECT_FALSE(r.spec.has_value());
    ASSERT_EQ(r.diagnostics.size(), 1u) << dump(r.diagnostics);
    const Diagnostic& d = r.diagnostics[0];
    EXPECT_EQ(d.severity, Severity::error);
    EXPECT_EQ(d.rule, rule) << dump(r.diagnostics);
    EXPECT_EQ(d.file, case_path_);
    EXPECT_EQ(d.line, line) << dump(r.diagnostics);
    EXPECT_EQ(d.column, column) << dump(r.diagnostics);
    EXPECT_EQ(d.message.rfind(key_path + ": ", 0), 0u) << "message: " << d.message;
    if (!fragment.empty()) {
      EXPECT_NE(d.message.find(fragment), std::string::npos) << "message: " << d.message;
    }
  }

  CaseSpec load_ok(const std::string& text) {
    CaseLoad r = load(text);
    EXPECT_TRUE(r.spec.has_value()) << "case text:\n" << text << dump(r.diagnostics);
    EXPECT_TRUE(r.diagnostics.empty()) << dump(r.diagnostics);
    return r.spec ? *r.spec : CaseSpec{};
  }

  std::string norm(const std::string& p) const { return fs::path(p).lexically_normal().string(); }

  TempDir dir_;
  std::string vert_, frag_, case_path_;
};

const UniformValue* find_uniform(const std::vector<UniformValue>& us, const std::string& name) {
  for (const auto& u : us)
    if (u.name == name) return &u;
  return nullptr;
}

// ---------------------------------------------------------------- errors

TEST_F(CaseLoaderTest, BadYamlSyntaxIllegalMapValue) {
  // Line 3 is indented under a plain scalar: yaml-cpp stops at its ':' (column 7).
  expect_one_error(kShaders + "name: t\n  size: [64, 64]\n", "case-yaml", 3, 7, "invalid YAML", "map value");
}

TEST_F(CaseLoaderTest, BadYamlSyntaxStrayBracket) {
  // The second ']' on line 2 (column 15) closes nothing.
  expect_one_error(kShaders + "size: [64, 64]]\n", "case-yaml", 2, 15, "invalid YAML");
}

TEST_F(CaseLoaderTest, EmptyFileIsAnError) {
  CaseLoad r = load("# only a comment\n");
  EXPECT_FALSE(r.spec.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u) << dump(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].rule, "case-yaml");
  EXPECT_EQ(r.diagnostics[0].line, 1);
  EXPECT_NE(r.diagnostics[0].message.find("empty"), std::string::npos) << r.diagnostics[0].message;
}

TEST_F(CaseLoaderTest, UnknownTopLevelKeyWithHint) {
  expect_one_error(kShaders + "camra: {position: [0, 0, 3]}\n", "case-unknown-key", 2, 1, "camra",
                   "unknown key 'camra' (did you mean 'camera'?)");
}

TEST_F(CaseLoaderTest, UnknownNestedKeyWithHint) {
  expect_one_error(kShaders + "camera:\n  postion: [0, 0, 3]\n", "case-unknown-key", 3, 3, "camera.postion",
                   "unknown key 'postion' (did you mean 'position'?)");
}

TEST_F(CaseLoaderTest, UnknownKeyInsideToleranceAndObjects) {
  expect_one_error(kShaders + "tolerance: {treshold: 0.01}\n", "case-unknown-key", 2, 13, "tolerance.treshold",
                   "did you mean 'threshold'?");
  expect_one_error(kShaders + "objects:\n  - " + kShaders + "    modl: {scale: 2}\n", "case-unknown-key", 4, 5,
                   "objects[0].modl", "did you mean 'model'?");
}

TEST_F(CaseLoaderTest, UnknownKeyFarFromEveryKeyHasNoHint) {
  CaseLoad r = load(kShaders + "zzzzzzzz: 1\n");
  ASSERT_EQ(r.diagnostics.size(), 1u) << dump(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].rule, "case-unknown-key");
  EXPECT_EQ(r.diagnostics[0].message.find("did you mean"), std::string::npos) << r.diagnostics[0].message;
}

TEST_F(CaseLoaderTest, StringWhereNumberGoes) {
  expect_one_error(kShaders + "camera: {fov: wide}\n", "case-type", 2, 15, "camera.fov",
                   "expected a finite number, got 'wide'");
}

TEST_F(CaseLoaderTest, QuotedNumberIsAString) {
  expect_one_error(kShaders + "camera: {fov: '45'}\n", "case-type", 2, 15, "camera.fov", "'45'");
}

TEST_F(CaseLoaderTest, StringInsideAVector) {
  expect_one_error(kShaders + "camera: {position: [0, zero, 3]}\n", "case-type", 2, 24, "camera.position[1]",
                   "'zero'");
}

TEST_F(CaseLoaderTest, StringInsideAUniform) {
  expect_one_error(kShaders + "uniforms: {lightPos: [1, two, 3]}\n", "case-type", 2, 26, "uniforms.lightPos[1]",
                   "'two'");
}

TEST_F(CaseLoaderTest, QuotedBoolUniformIsAString) {
  expect_one_error(kShaders + "uniforms:\n  flag: 'true'\n", "case-type", 3, 9, "uniforms.flag");
}

TEST_F(CaseLoaderTest, Vec3WithTwoNumbers) {
  expect_one_error(kShaders + "camera: {position: [0, 3]}\n", "case-type", 2, 20, "camera.position",
                   "expected a list of 3 numbers, got a list of 2");
}

TEST_F(CaseLoaderTest, TranslateWithFourNumbers) {
  expect_one_error(kShaders + "model:\n  translate: [1, 2, 3, 4]\n", "case-type", 3, 14, "model.translate",
                   "expected a list of 3 numbers, got a list of 4");
}

TEST_F(CaseLoaderTest, MatrixRowsOfDifferentLengths) {
  expect_one_error(kShaders + "uniforms:\n  m: [[1, 0], [0, 1, 0]]\n", "case-type", 3, 15, "uniforms.m[1]",
                   "same length (2)");
}

TEST_F(CaseLoaderTest, BadCameraAndModelValues) {
  expect_one_error(kShaders + "camera: {position: [0, 0, 0]}\n", "case-value", 2, 9, "camera", "must differ");
  expect_one_error(kShaders + "camera: {fov: 180}\n", "case-value", 2, 15, "camera.fov", "between 0 and 180");
  expect_one_error(kShaders + "camera: {near: 2, far: 1}\n", "case-value", 2, 9, "camera", "0 < near < far");
  expect_one_error(kShaders + "model: {rotate: {axis: [0, 0, 0], degrees: 30}}\n", "case-value", 2, 24,
                   "model.rotate.axis", "must not be zero");
  expect_one_error(kShaders + "model: {scale: big}\n", "case-type", 2, 16, "model.scale", "'big'");
}

TEST_F(CaseLoaderTest, MissingVertexShaderFile) {
  expect_one_error("shaders: {vertex: ../shaders/nope.vert, fragment: ../shaders/a.frag}\n", "case-missing-file",
                   1, 19, "shaders.vertex", "file not found: " + norm(dir_.str("shaders/nope.vert")));
}

TEST_F(CaseLoaderTest, MissingFragmentShaderFileInBlockStyle) {
  expect_one_error("shaders:\n  vertex: ../shaders/a.vert\n  fragment: ../shaders/missing.frag\n",
                   "case-missing-file", 3, 13, "shaders.fragment", "missing.frag");
}

TEST_F(CaseLoaderTest, MissingShadersKey) {
  expect_one_error("name: t\nsize: [64, 64]\n", "case-missing-key", 1, 1, "shaders",
                   "missing required key 'shaders'");
}

TEST_F(CaseLoaderTest, MissingFragmentKey) {
  expect_one_error("shaders: {vertex: ../shaders/a.vert}\n", "case-missing-key", 1, 10, "shaders",
                   "missing required key 'fragment'");
}

TEST_F(CaseLoaderTest, ObjectWithoutShaders) {
  expect_one_error(kShaders + "objects:\n  - model: {scale: 2}\n", "case-missing-key", 3, 5, "objects[0]",
                   "missing required key 'shaders'");
}

TEST_F(CaseLoaderTest, BadGoldenExtension) {
  expect_one_error(kShaders + "golden: out.jpg\n", "case-value", 2, 9, "golden", "'.jpg'");
  expect_one_error(kShaders + "golden: out\n", "case-value", 2, 9, "golden", ".png or .exr");
}

TEST_F(CaseLoaderTest, UnknownToleranceProfile) {
  expect_one_error(kShaders + "tolerance: strcit\n", "case-value", 2, 12, "tolerance",
                   "did you mean 'strict'?");
  expect_one_error(kShaders + "tolerance: {profile: lenent}\n", "case-value", 2, 22, "tolerance.profile",
                   "did you mean 'lenient'?");
}

TEST_F(CaseLoaderTest, BadToleranceNumbers) {
  expect_one_error(kShaders + "tolerance: {radius: 1.5}\n", "case-value", 2, 21, "tolerance.radius");
  expect_one_error(kShaders + "tolerance: {max_failing: -3}\n", "case-value", 2, 26, "tolerance.max_failing");
  expect_one_error(kShaders + "tolerance: {threshold: -0.1}\n", "case-value", 2, 24, "tolerance.threshold");
}

TEST_F(CaseLoaderTest, DuplicateUniformThroughNesting) {
  expect_one_error(kShaders + "uniforms:\n  material.ambient: [1, 0, 0]\n  material: {ambient: [0, 1, 0]}\n",
                   "case-duplicate", 4, 23, "uniforms.material.ambient",
                   "uniform 'material.ambient' is bound twice (first at line 3)");
}

TEST_F(CaseLoaderTest, EmptyMappingAsUniformValueIsAnError) {
  // Not silently "a struct with no members", which left the uniform unbound.
  expect_one_error(kShaders + "uniforms:\n  lightPos: {}\n", "case-type", 3, 13, "uniforms.lightPos",
                   "expected a value or struct members, got an empty mapping");
}
TEST_F(CaseLoaderTest, EmptyUniformNameIsAnError) {
  expect_one_error(kShaders + "uniforms:\n  \"\": 3\n", "case-type", 3, 3, "uniforms",
                   "a uniform name must be non-empty text");
}
TEST_F(CaseLoaderTest, KeyThatIsAListIsAnError) {
  expect_one_error(kShaders + "? [a, b]\n: 1\n", "case-type", 2, 3, "(key)", "a key must be plain text");
}
TEST_F(CaseLoaderTest, DuplicateUniformKey) {
  expect_one_error(kShaders + "uniforms:\n  k: 1\n  k: 2\n", "case-duplicate", 4, 6, "uniforms.k",
                   "first at line 3");
}

TEST_F(CaseLoaderTest, DuplicateTopLevelKeyIsAnError) {
  // yaml-cpp keeps both keys and a lookup sees the first: the second block used to vanish silently.
  expect_one_error(kShaders + "uniforms:\n  objectColor: [1, 0, 0]\nuniforms:\n  lightPos: [1, 2, 3]\n",
                   "case-duplicate", 4, 1, "uniforms", "duplicate key 'uniforms' (first at line 2)");
  expect_one_error(kShaders + "camera:\n  fov: 30\n  fov: 60\n", "case-duplicate", 4, 3, "camera.fov",
                   "first at line 3");
}

TEST_F(CaseLoaderTest, EmptyValueIsReportedAtItsKey) {
  // yaml-cpp places an empty value at the next token (here line 3); the error belongs on line 2.
  expect_one_error(kShaders + "camera:\nsize: [64, 64]\n", "case-type", 2, 1, "camera", "expected a mapping");
  expect_one_error(kShaders + "camera:\n  position:\n  fov: 30\n", "case-type", 3, 3, "camera.position",
                   "got nothing");
  expect_one_error(kShaders + "uniforms:\n  k:\n  j: 1\n", "case-type", 3, 3, "uniforms.k", "got nothing");
}

TEST_F(CaseLoaderTest, BadSize) {
  struct Bad {
    std::string value;
    std::string rule;
  };
  for (const Bad& b : std::vector<Bad>{{"[0, 64]", "case-value"},
                                       {"[64.5, 64]", "case-value"},
                                       {"[64, 8192]", "case-value"},
                                       {"[-1, 64]", "case-value"},
                                       {"256", "case-type"},
                                       {"[64]", "case-type"},
                                       {"[64, 64, 1]", "case-type"}})
    expect_one_error(kShaders + "size: " + b.value + "\n", b.rule, 2, 7, "size");
  expect_one_error(kShaders + "size: [64, tall]\n", "case-type", 2, 12, "size[1]", "'tall'");
}

TEST_F(CaseLoaderTest, EveryErrorOfAFileIsReported) {
  std::string text = kShaders +                        // 1
                     "camra: {position: [0, 0, 3]}\n"  // 2: unknown key
                     "size: [64, big]\n"               // 3: wrong type
                     "golden: out.tga\n";              // 4: bad extension
  CaseLoad r = load(text);
  EXPECT_FALSE(r.spec.has_value());
  ASSERT_EQ(r.diagnostics.size(), 3u) << dump(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].rule, "case-unknown-key");
  EXPECT_EQ(r.diagnostics[0].line, 2);
  EXPECT_EQ(r.diagnostics[0].column, 1);
  EXPECT_EQ(r.diagnostics[1].rule, "case-type");
  EXPECT_EQ(r.diagnostics[1].line, 3);
  EXPECT_EQ(r.diagnostics[1].column, 12);
  EXPECT_EQ(r.diagnostics[2].rule, "case-value");
  EXPECT_EQ(r.diagnostics[2].line, 4);
  EXPECT_EQ(r.diagnostics[2].column, 9);
  for (const auto& d : r.diagnostics) EXPECT_EQ(d.severity, Severity::error);
}

TEST_F(CaseLoaderTest, ErrorsInSeveralObjectsAreAllReported) {
  std::string text = "shaders: {vertex: ../shaders/x.vert, fragment: ../shaders/a.frag}\n"  // 1: missing file
                     "objects:\n"
                     "  - shaders: {vertex: ../shaders/a.vert, fragment: ../shaders/y.frag}\n"  // 3: missing
                     "    uniforms: {c: [1, 2, x]}\n";                                         // 4: type
  CaseLoad r = load(text);
  ASSERT_EQ(r.diagnostics.size(), 3u) << dump(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].line, 1);
  EXPECT_EQ(r.diagnostics[1].line, 3);
  EXPECT_EQ(r.diagnostics[1].message.rfind("objects[0].shaders.fragment: ", 0), 0u) << r.diagnostics[1].message;
  EXPECT_EQ(r.diagnostics[2].line, 4);
  EXPECT_EQ(r.diagnostics[2].message.rfind("objects[0].uniforms.c[2]: ", 0), 0u) << r.diagnostics[2].message;
}

TEST_F(CaseLoaderTest, LoadCaseFileOnMissingFile) {
  CaseLoad r = load_case_file(dir_.str("cases/none.yaml"));
  EXPECT_FALSE(r.spec.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].rule, "case-missing-file");
  EXPECT_EQ(r.diagnostics[0].file, dir_.str("cases/none.yaml"));
}

// ---------------------------------------------------------------- valid cases

TEST_F(CaseLoaderTest, Defaults) {
  CaseSpec c = load_ok(kShaders);
  EXPECT_EQ(c.file, case_path_);
  EXPECT_EQ(c.name, "my-case");  // the file's stem
  EXPECT_EQ(c.width, 256);
  EXPECT_EQ(c.height, 256);
  EXPECT_EQ(c.camera.position, (Vec3{0, 0, 3}));
  EXPECT_EQ(c.camera.target, (Vec3{0, 0, 0}));
  EXPECT_EQ(c.camera.up, (Vec3{0, 1, 0}));
  EXPECT_EQ(c.camera.fov, 45);
  EXPECT_EQ(c.clear, (std::array<double, 4>{0, 0, 0, 1}));
  EXPECT_EQ(c.golden, "");
  EXPECT_EQ(c.tolerance.profile, "default");
  EXPECT_DOUBLE_EQ(c.tolerance.threshold, 2.5 / 255.0);
  EXPECT_EQ(c.tolerance.radius, 1);
  ASSERT_EQ(c.objects.size(), 1u);
  EXPECT_EQ(c.objects[0].name, "main");
  EXPECT_EQ(c.objects[0].shaders.vertex, norm(vert_));
  EXPECT_EQ(c.objects[0].shaders.fragment, norm(frag_));
  EXPECT_EQ(c.objects[0].shaders.vertex_pos.line, 1);
  EXPECT_EQ(c.objects[0].shaders.vertex_pos.column, 19);
  EXPECT_EQ(c.objects[0].shaders.fragment_pos.column, 48);
  EXPECT_TRUE(c.objects[0].uniforms.empty());
  EXPECT_EQ(c.objects[0].model.scale, (Vec3{1, 1, 1}));
}

TEST_F(CaseLoaderTest, ExplicitTopLevelValues) {
  CaseSpec c = load_ok(kShaders +
                       "name: custom\n"
                       "description: catches things\n"
                       "size: [320, 200]\n"
                       "camera: {position: [1, 2, 3], target: [0, 1, 0], fov: 60, near: 0.5, far: 50}\n"
                       "clear: [0.1, 0.2, 0.3]\n"
                       "golden: ../golden/x.PNG\n");
  EXPECT_EQ(c.name, "custom");
  EXPECT_EQ(c.description, "catches things");
  EXPECT_EQ(c.width, 320);
  EXPECT_EQ(c.height, 200);
  EXPECT_EQ(c.camera.position, (Vec3{1, 2, 3}));
  EXPECT_EQ(c.camera.target, (Vec3{0, 1, 0}));
  EXPECT_EQ(c.camera.fov, 60);
  EXPECT_EQ(c.camera.near_plane, 0.5);
  EXPECT_EQ(c.camera.far_plane, 50);
  EXPECT_EQ(c.clear, (std::array<double, 4>{0.1, 0.2, 0.3, 1}));
  EXPECT_EQ(c.golden, norm(dir_.str("golden/x.PNG")));  // resolved; need not exist
  EXPECT_EQ(c.golden_pos.line, 7);
  EXPECT_EQ(c.golden_pos.column, 9);
}

TEST_F(CaseLoaderTest, NestedUniformMaps) {
  CaseSpec c = load_ok(kShaders +
                       "uniforms:\n"
                       "  material: {ambient: [0.1, 0.2, 0.3], shininess: 32}\n"
                       "  light:\n"
                       "    position: [1, 2, 3]\n");
  const auto& us = c.objects[0].uniforms;
  ASSERT_EQ(us.size(), 3u);
  const UniformValue* amb = find_uniform(us, "material.ambient");
  ASSERT_NE(amb, nullptr);
  EXPECT_EQ(amb->key_path, "uniforms.material.ambient");
  EXPECT_EQ(amb->values, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(amb->outer, 3);
  EXPECT_EQ(amb->inner, 0);
  EXPECT_EQ(amb->pos.line, 3);
  EXPECT_EQ(amb->pos.column, 23);
  const UniformValue* sh = find_uniform(us, "material.shininess");
  ASSERT_NE(sh, nullptr);
  EXPECT_EQ(sh->outer, 0);
  EXPECT_EQ(sh->values, (std::vector<double>{32}));
  EXPECT_EQ(sh->kinds, (std::vector<UniformValue::Scalar>{UniformValue::Scalar::integer}));
  const UniformValue* lp = find_uniform(us, "light.position");
  ASSERT_NE(lp, nullptr);
  EXPECT_EQ(lp->key_path, "uniforms.light.position");
  EXPECT_EQ(lp->pos.line, 5);
  EXPECT_EQ(lp->pos.column, 15);
}

TEST_F(CaseLoaderTest, ArraysOfStructs) {
  CaseSpec c = load_ok(kShaders +
                       "uniforms:\n"
                       "  lights:\n"
                       "    - {position: [1, 2, 3], color: [1, 1, 1]}\n"
                       "    - position: [4, 5, 6]\n");
  const auto& us = c.objects[0].uniforms;
  ASSERT_EQ(us.size(), 3u);
  EXPECT_NE(find_uniform(us, "lights[0].position"), nullptr);
  EXPECT_NE(find_uniform(us, "lights[0].color"), nullptr);
  const UniformValue* p1 = find_uniform(us, "lights[1].position");
  ASSERT_NE(p1, nullptr);
  EXPECT_EQ(p1->values, (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(p1->key_path, "uniforms.lights[1].position");
  EXPECT_EQ(p1->pos.line, 5);
  EXPECT_EQ(p1->pos.column, 17);
}

TEST_F(CaseLoaderTest, MatricesAreListsOfColumns) {
  CaseSpec c = load_ok(kShaders +
                       "uniforms:\n"
                       "  model: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [2, 3, 4, 1]]\n"
                       "  m2: [[1, 2], [3, 4]]\n");
  const UniformValue* m = find_uniform(c.objects[0].uniforms, "model");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->outer, 4);
  EXPECT_EQ(m->inner, 4);
  ASSERT_EQ(m->values.size(), 16u);
  EXPECT_EQ(m->values[12], 2);  // the translation is the 4th column
  EXPECT_EQ(m->values[13], 3);
  EXPECT_EQ(m->values[14], 4);
  EXPECT_EQ(m->values[15], 1);
  const UniformValue* m2 = find_uniform(c.objects[0].uniforms, "m2");
  ASSERT_NE(m2, nullptr);
  EXPECT_EQ(m2->values, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(m2->outer, 2);
  EXPECT_EQ(m2->inner, 2);
}

TEST_F(CaseLoaderTest, ScalarKinds) {
  CaseSpec c = load_ok(kShaders +
                       "uniforms: {b: true, f: False, i: 3, n: -2, x: 1.5, e: 1e3, h: .5, "
                       "v: [1, 2.0, true]}\n");
  using K = UniformValue::Scalar;
  const auto& us = c.objects[0].uniforms;
  struct Want {
    const char* name;
    double value;
    K kind;
  };
  for (const Want& w : std::vector<Want>{{"b", 1, K::boolean},
                                         {"f", 0, K::boolean},
                                         {"i", 3, K::integer},
                                         {"n", -2, K::integer},
                                         {"x", 1.5, K::number},
                                         {"e", 1000, K::number},
                                         {"h", 0.5, K::number}}) {
    const UniformValue* u = find_uniform(us, w.name);
    ASSERT_NE(u, nullptr) << w.name;
    EXPECT_EQ(u->outer, 0) << w.name;
    ASSERT_EQ(u->values.size(), 1u) << w.name;
    EXPECT_EQ(u->values[0], w.value) << w.name;
    ASSERT_EQ(u->kinds.size(), 1u) << w.name;
    EXPECT_EQ(u->kinds[0], w.kind) << w.name;
  }
  const UniformValue* v = find_uniform(us, "v");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->kinds, (std::vector<K>{K::integer, K::number, K::boolean}));
  EXPECT_EQ(v->values, (std::vector<double>{1, 2, 1}));
}

TEST_F(CaseLoaderTest, ObjectsWithTheirOwnShadersAndModel) {
  CaseSpec c = load_ok(kShaders +
                       "uniforms: {objectColor: [1, 0.5, 0.31]}\n"
                       "objects:\n"
                       "  - name: lamp\n"
                       "    shaders: {vertex: ../shaders/b.vert, fragment: ../shaders/a.frag}\n"
                       "    model: {translate: [1.2, 1, 2], scale: 0.2, rotate: {axis: [0, 0, 1], degrees: 30}}\n"
                       "    uniforms: {color: [1, 1, 1]}\n"
                       "  - shaders: {vertex: ../shaders/a.vert, fragment: ../shaders/a.frag}\n");
  ASSERT_EQ(c.objects.size(), 3u);
  EXPECT_EQ(c.objects[0].name, "main");
  ASSERT_EQ(c.objects[0].uniforms.size(), 1u);
  EXPECT_EQ(c.objects[0].uniforms[0].name, "objectColor");
  const ObjectSpec& lamp = c.objects[1];
  EXPECT_EQ(lamp.name, "lamp");
  EXPECT_EQ(lamp.shaders.vertex, norm(dir_.str("shaders/b.vert")));
  EXPECT_EQ(lamp.shaders.vertex_pos.line, 5);
  EXPECT_EQ(lamp.model.translate, (Vec3{1.2, 1, 2}));
  EXPECT_EQ(lamp.model.scale, (Vec3{0.2, 0.2, 0.2}));
  EXPECT_EQ(lamp.model.axis, (Vec3{0, 0, 1}));
  EXPECT_EQ(lamp.model.degrees, 30);
  ASSERT_EQ(lamp.uniforms.size(), 1u);
  EXPECT_EQ(lamp.uniforms[0].name, "color");
  EXPECT_EQ(lamp.uniforms[0].key_path, "objects[0].uniforms.color");
  EXPECT_EQ(lamp.uniforms[0].pos.line, 7);
  EXPECT_EQ(c.objects[2].name, "object2");
  EXPECT_TRUE(c.objects[2].uniforms.empty());
  EXPECT_EQ(c.objects[2].model.scale, (Vec3{1, 1, 1}));
}

TEST_F(CaseLoaderTest, ToleranceAsProfile) {
  CaseSpec c = load_ok(kShaders + "tolerance: strict\n");
  EXPECT_EQ(c.tolerance.profile, "strict");
  EXPECT_DOUBLE_EQ(c.tolerance.threshold, 1.5 / 255.0);
  EXPECT_EQ(c.tolerance.radius, 0);
  EXPECT_EQ(c.tolerance.max_failing, 0);

  c = load_ok(kShaders + "tolerance: {profile: lenient}\n");
  EXPECT_EQ(c.tolerance.profile, "lenient");
  EXPECT_DOUBLE_EQ(c.tolerance.threshold, 4.5 / 255.0);
  EXPECT_EQ(c.tolerance.failing_per_256k, 64.0);

  c = load_ok(kShaders + "tolerance: exact\n");
  EXPECT_EQ(c.tolerance.threshold, 0);
  EXPECT_EQ(c.tolerance.radius, 0);
  EXPECT_EQ(c.tolerance.max_failing, 0);
}

TEST_F(CaseLoaderTest, ToleranceAsExplicitNumbers) {
  CaseSpec c = load_ok(kShaders + "tolerance: {threshold: 0.02, relative: 0.1, radius: 2, max_failing: 10}\n");
  EXPECT_EQ(c.tolerance.profile, "custom");
  EXPECT_EQ(c.tolerance.threshold, 0.02);
  EXPECT_EQ(c.tolerance.relative, 0.1);
  EXPECT_EQ(c.tolerance.radius, 2);
  EXPECT_EQ(c.tolerance.max_failing, 10);
  EXPECT_EQ(c.tolerance.allowed_failing(256, 256), 10);

  // A profile refined by a number: the profile's other values stay.
  c = load_ok(kShaders + "tolerance: {profile: strict, max_failing: 5}\n");
  EXPECT_EQ(c.tolerance.profile, "custom");
  EXPECT_DOUBLE_EQ(c.tolerance.threshold, 1.5 / 255.0);
  EXPECT_EQ(c.tolerance.radius, 0);
  EXPECT_EQ(c.tolerance.max_failing, 5);
}

TEST(CaseLoaderShipped, EveryShippedCaseLoadsCleanly) {
  Diagnostics ds;
  std::vector<std::string> files = find_case_files({std::string(SC_SOURCE_DIR) + "/cases"}, ds);
  EXPECT_TRUE(ds.empty()) << dump(ds);
  ASSERT_GE(files.size(), 10u);
  for (const auto& f : files) {
    CaseLoad r = load_case_file(f);
    EXPECT_TRUE(r.spec.has_value()) << f << "\n" << dump(r.diagnostics);
    EXPECT_TRUE(r.diagnostics.empty()) << f << "\n" << dump(r.diagnostics);
  }
}

}  // namespace

// ---------------------------------------------------------------- expect, requires

namespace {

TEST_F(CaseLoaderTest, ExpectFailShortAndLongForms) {
  CaseSpec a = load_ok(kShaders + "expect: fail\n");
  EXPECT_TRUE(a.expect.fail);
  EXPECT_EQ(a.expect.pos.line, 2);
  CaseSpec b = load_ok(kShaders + "expect: {verdict: fail, on: softpipe, reason: 'Mesa bug 1234'}\n");
  EXPECT_TRUE(b.expect.fail);
  EXPECT_EQ(b.expect.on, "softpipe");
  EXPECT_EQ(b.expect.reason, "Mesa bug 1234");
  EXPECT_FALSE(load_ok(kShaders + "expect: pass\n").expect.fail);
  expect_one_error(kShaders + "expect: maybe\n", "case-value", 2, 9, "expect", "'fail' or 'pass'");
  expect_one_error(kShaders + "expect: {verdict: fail, when: x}\n", "case-unknown-key", 2, 25, "expect.when");
  expect_one_error(kShaders + "expect: {on: softpipe}\n", "case-missing-key", 2, 9, "expect", "verdict");
}

TEST_F(CaseLoaderTest, RequiresBackendsExtensionsAndVersions) {
  CaseSpec s = load_ok(kShaders + "requires: [egl, GL_ARB_gpu_shader_fp64, 'gl >= 4.1']\n");
  ASSERT_EQ(s.required.size(), 3u);
  EXPECT_EQ(s.required[1].text, "GL_ARB_gpu_shader_fp64");
  EXPECT_EQ(s.required[1].pos.column, 17);
  EXPECT_EQ(load_ok(kShaders + "requires: osmesa\n").required.size(), 1u);
  expect_one_error(kShaders + "requires: [vulkan]\n", "case-value", 2, 12, "requires[0]", "unknown requirement");
  expect_one_error(kShaders + "requires: ['gl >= four']\n", "case-value", 2, 12, "requires[0]");
}

}  // namespace
