// Textures, camera values, angles and texture units in case files (cases/case_values.h),
// the generators and the content keys of run/textures.h, and declared uniform array
// sizes (render/uniform_arrays.h): every error with its position and full message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cases/case_loader.h"
#include "run/textures.h"
#include "render/uniform_arrays.h"
#include "test_util.h"

namespace fs = std::filesystem;
using namespace sc;
using sc_test::dump;
using sc_test::TempDir;

namespace {

const std::string kShaders = "shaders: {vertex: ../shaders/a.vert, fragment: ../shaders/a.frag}\n";

class CaseValuesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write("shaders/a.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n");
    dir_.write("shaders/a.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    dir_.write("textures/t.png", "not really a PNG: the loader only checks that the file is there");
    fs::create_directories(dir_.path() / "cases");
    case_path_ = dir_.str("cases/c.yaml");
  }
  CaseLoad load(const std::string& text) { return load_case_text(kShaders + text, case_path_); }
  const UniformValue& only(const CaseLoad& r, const std::string& name) {
    static UniformValue none;
    if (!r.spec) return none;
    for (const UniformValue& u : r.spec->objects[0].uniforms)
      if (u.name == name) return u;
    return none;
  }
  // Exactly one error, at line:column (of the whole file, shaders line included), with this message.
  void expect_error(const std::string& text, int line, int column, const std::string& rule, const std::string& message) {
    SCOPED_TRACE(text);
    CaseLoad r = load(text);
    EXPECT_FALSE(r.spec.has_value());
    ASSERT_EQ(r.diagnostics.size(), 1u) << dump(r.diagnostics);
    EXPECT_EQ(r.diagnostics[0].line, line) << dump(r.diagnostics);
    EXPECT_EQ(r.diagnostics[0].column, column) << dump(r.diagnostics);
    EXPECT_EQ(r.diagnostics[0].rule, rule);
    EXPECT_EQ(r.diagnostics[0].message, message);
  }
  TempDir dir_;
  std::string case_path_;
};

TEST_F(CaseValuesTest, FileTextureWithTheChaptersDefaults) {
  CaseLoad r = load("uniforms:\n  material.diffuse: {texture: ../textures/t.png}\n");
  ASSERT_TRUE(r.spec) << dump(r.diagnostics);
  const UniformValue& u = only(r, "material.diffuse");
  ASSERT_TRUE(u.texture.has_value());
  EXPECT_EQ(u.texture->file, fs::path(dir_.str("textures/t.png")).lexically_normal().string());
  EXPECT_EQ(u.texture->unit, 0);
  EXPECT_EQ(u.texture->sampler.wrap_s, TextureWrap::repeat);
  EXPECT_EQ(u.texture->sampler.wrap_t, TextureWrap::repeat);
  EXPECT_EQ(u.texture->sampler.min_filter, TextureFilter::linear_mipmap_linear);
  EXPECT_EQ(u.texture->sampler.mag_filter, TextureFilter::linear);
  EXPECT_TRUE(u.texture->sampler.mipmaps);
  EXPECT_EQ(u.pos.line, 3);
  EXPECT_TRUE(u.values.empty());
}

TEST_F(CaseValuesTest, SamplerStateAndUnitsInFileOrder) {
  CaseLoad r = load(
      "uniforms:\n"
      "  material:\n"
      "    diffuse: {texture: ../textures/t.png, wrap: [GL_CLAMP_TO_EDGE, mirrored_repeat], filter: nearest}\n"
      "    specular: {generate: solid, color: [0.5, 0.5, 0.5], filter: [linear_mipmap_nearest, nearest]}\n"
      "    emission: {generate: checker, unit: 0, mipmaps: false, filter: linear}\n");
  ASSERT_TRUE(r.spec) << dump(r.diagnostics);
  const UniformValue &d = only(r, "material.diffuse"), &s = only(r, "material.specular"), &e = only(r, "material.emission");
  ASSERT_TRUE(d.texture && s.texture && e.texture);
  EXPECT_EQ(e.texture->unit, 0);  // asked for
  EXPECT_EQ(d.texture->unit, 1);  // the lowest free ones, in file order
  EXPECT_EQ(s.texture->unit, 2);
  EXPECT_EQ(d.texture->sampler.wrap_s, TextureWrap::clamp_to_edge);
  EXPECT_EQ(d.texture->sampler.wrap_t, TextureWrap::mirrored_repeat);
  EXPECT_EQ(d.texture->sampler.min_filter, TextureFilter::nearest);
  EXPECT_EQ(d.texture->sampler.mag_filter, TextureFilter::nearest);
  EXPECT_EQ(s.texture->sampler.min_filter, TextureFilter::linear_mipmap_nearest);
  EXPECT_EQ(s.texture->sampler.mag_filter, TextureFilter::nearest);
  EXPECT_FALSE(e.texture->sampler.mipmaps);
  EXPECT_EQ(e.texture->generator, TextureSource::Generator::checker);
}

TEST_F(CaseValuesTest, TextureErrorsAtTheirValues) {
  expect_error("uniforms:\n  material.diffuse: {texture: ../textures/missing.png}\n", 3, 31, "case-missing-file",
               "uniforms.material.diffuse.texture: file not found: " +
                   fs::path(dir_.str("textures/missing.png")).lexically_normal().string());
  expect_error("uniforms:\n  material.diffuse: {texture: ../textures/t.jpg}\n", 3, 31, "case-value",
               "uniforms.material.diffuse.texture: a texture must be a .png or .exr file, got '.jpg'");
  expect_error("uniforms:\n  a: {texture: ../textures/t.png, unit: 3}\n  b: {generate: solid, color: [1, 0, 0], unit: 3}\n",
               4, 6, "case-value",
               "uniforms.b: texture unit 3 already holds 'a' (line 3): two samplers on one unit read the same texture; "
               "give each its own unit, or leave `unit:` out and let the case assign them");
  expect_error("uniforms:\n  a: {texture: ../textures/t.png, mipmaps: false}\n", 3, 6, "case-value",
               "uniforms.a: the filter linear_mipmap_linear reads mipmaps, but the texture has none (mipmaps: false): GL "
               "would sample it as black; use filter: linear or mipmaps: true");
  expect_error("uniforms:\n  a: {texture: ../textures/t.png, wrap: repaet}\n", 3, 41, "case-value",
               "uniforms.a.wrap: unknown wrap mode 'repaet' (repeat, clamp_to_edge or mirrored_repeat; did you mean "
               "'repeat'?)");
  expect_error("uniforms:\n  a: {texture: ../textures/t.png, unit: 16}\n", 3, 41, "case-value",
               "uniforms.a.unit: a texture unit is a whole number from 0 to 15");
  expect_error("uniforms:\n  a: {generate: chequer}\n", 3, 17, "case-value",
               "uniforms.a.generate: unknown generator 'chequer' (solid, checker, regions or gradient; did you mean "
               "'checker'?)");
  expect_error("uniforms:\n  a: {generate: regions, grid: [2, 2], colors: [[1, 0, 0]]}\n", 3, 48, "case-type",
               "uniforms.a.colors: expected a list of 4 colours, got a list of 1");
  expect_error("uniforms:\n  a: {generate: solid, color: [2, 0, 0]}\n", 3, 32, "case-value",
               "uniforms.a.color[0]: a colour component must be from 0 to 1");
  expect_error("uniforms:\n  a: {generate: checker, size: 32, cells: 4, colour: [1, 0, 0]}\n", 3, 46, "case-unknown-key",
               "uniforms.a.colour: unknown key 'colour' (did you mean 'colors'?)");
}

TEST_F(CaseValuesTest, CameraValuesAndAngles) {
  CaseLoad r = load(
      "camera: {position: [0, 3, 4], target: [0, 0, 0]}\n"
      "uniforms:\n"
      "  light: {position: camera, direction: camera, cutOff: {cos_deg: 12.5}, outerCutOff: {cos_deg: 17.5}}\n"
      "  eye: {camera: position}\n"
      "  look: {camera: direction}\n");
  ASSERT_TRUE(r.spec) << dump(r.diagnostics);
  EXPECT_EQ(only(r, "light.position").values, (std::vector<double>{0, 3, 4}));
  EXPECT_EQ(only(r, "eye").values, (std::vector<double>{0, 3, 4}));
  const std::vector<double> down{0, -0.6, -0.8};
  for (const char* n : {"light.direction", "look"}) {
    const UniformValue& d = only(r, n);
    ASSERT_EQ(d.values.size(), 3u) << n;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.values[i], down[i], 1e-15) << n;
    EXPECT_EQ(d.outer, 3);
  }
  EXPECT_DOUBLE_EQ(only(r, "light.cutOff").values.at(0), std::cos(12.5 * M_PI / 180));
  EXPECT_NEAR(only(r, "light.outerCutOff").values.at(0), 0.9537169507482269, 1e-15);
  EXPECT_EQ(only(r, "light.cutOff").outer, 0);
  expect_error("uniforms:\n  light.colour: camera\n", 3, 17, "case-value",
               "uniforms.light.colour: 'camera' gives the camera's position or the direction it looks in: write "
               "{camera: position} or {camera: direction} for 'light.colour'");
  expect_error("uniforms:\n  light.cutOff: {cos_deg: twelve}\n", 3, 27, "case-type",
               "uniforms.light.cutOff.cos_deg: expected a finite number, got 'twelve'");
}

TEST_F(CaseValuesTest, ArraysOfStructsInThreeSpellings) {
  CaseLoad r = load(
      "uniforms:\n"
      "  pointLights:\n"
      "    - {position: [1, 0, 0], constant: 1.0}\n"
      "    - {position: [2, 0, 0]}\n"
      "  pointLights[3]: {position: [4, 0, 0]}\n"
      "  pointLights[2].position: [3, 0, 0]\n");
  ASSERT_TRUE(r.spec) << dump(r.diagnostics);
  EXPECT_EQ(only(r, "pointLights[0].position").values, (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(only(r, "pointLights[0].constant").values, (std::vector<double>{1}));
  EXPECT_EQ(only(r, "pointLights[1].position").values, (std::vector<double>{2, 0, 0}));
  EXPECT_EQ(only(r, "pointLights[2].position").values, (std::vector<double>{3, 0, 0}));
  EXPECT_EQ(only(r, "pointLights[3].position").values, (std::vector<double>{4, 0, 0}));
}

TEST(Textures, GeneratorsAreExactEightBitCodes) {
  TextureSource s;
  s.generator = TextureSource::Generator::checker;
  s.width = s.height = 8;
  s.cells_x = s.cells_y = 2;
  s.colors = {{1, 0, 0, 1}, {0, 0, 1, 1}};
  Image c = generate_texture(s);
  ASSERT_EQ(c.width, 8);
  EXPECT_EQ(c.at(0, 0, 0), 1.0f);   // square (0, 0): colors[0]
  EXPECT_EQ(c.at(4, 0, 2), 1.0f);   // square (1, 0): colors[1]
  EXPECT_EQ(c.at(4, 4, 0), 1.0f);   // square (1, 1): colors[0]
  s.generator = TextureSource::Generator::regions;
  s.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0.5, 0.5, 0.5, 1}};
  Image r = generate_texture(s);
  EXPECT_EQ(r.at(7, 0, 1), 1.0f);   // row 0 (t = 0), column 1
  EXPECT_EQ(r.at(0, 7, 2), 1.0f);   // row 1, column 0
  EXPECT_FLOAT_EQ(r.at(7, 7, 0), 128.0f / 255.0f);  // 0.5 rounds to code 128
  s.generator = TextureSource::Generator::gradient;
  s.axis = 1;
  s.colors = {{0, 0, 0, 1}, {1, 1, 1, 1}};
  Image g = generate_texture(s);
  EXPECT_FLOAT_EQ(g.at(3, 0, 0), 16.0f / 255.0f);   // texel 0 of 8: 1/16 of the way, code 16
  EXPECT_FLOAT_EQ(g.at(3, 7, 0), 239.0f / 255.0f);  // texel 7: 15/16, code 239
}

TEST(Textures, KeysFollowContentNotNames) {
  TempDir dir;
  TextureSource a, b, c;
  a.file = dir.write("a.png", "same bytes");
  b.file = dir.write("b.png", "same bytes");
  c.file = dir.write("c.png", "other bytes");
  Digest ka, kb, kc;
  std::string why;
  ASSERT_TRUE(texture_key(a, ka, why) && texture_key(b, kb, why) && texture_key(c, kc, why)) << why;
  EXPECT_EQ(ka, kb);
  EXPECT_NE(ka, kc);
  TextureSource g1, g2;
  g1.generator = g2.generator = TextureSource::Generator::solid;
  g1.colors = {{0.5, 0.5, 0.5, 1}};
  g2.colors = {{0.5, 0.5, 0.501, 1}};  // the same 8-bit code
  Digest k1, k2;
  ASSERT_TRUE(texture_key(g1, k1, why) && texture_key(g2, k2, why));
  EXPECT_EQ(k1, k2);
  TextureSource gone;
  gone.file = dir.str("gone.png");
  EXPECT_FALSE(texture_key(gone, k1, why));
  EXPECT_NE(why.find("cannot read texture " + gone.file), std::string::npos) << why;
}

TEST(Textures, GeneratedTexturesAreDecodedOncePerContent) {
  TextureSource s;
  s.generator = TextureSource::Generator::solid;
  s.width = s.height = 4;
  s.colors = {{0.25, 0.5, 0.75, 1}};
  long long texels = 0;
  TextureRef first, second;
  std::string why;
  ASSERT_TRUE(load_texture(s, texels, first, why)) << why;
  ASSERT_TRUE(load_texture(s, texels, second, why)) << why;
  EXPECT_EQ(first.get(), second.get());  // the same decoded pixels, from the cache
  EXPECT_EQ(texels, 32);                 // but both count against the draw's budget
  EXPECT_TRUE(first->eight_bit);
}

TEST(UniformArrays, DeclaredSizesFromLiteralsDefinesAndConstants) {
  const DeclaredArrays a = declared_uniform_arrays(
      "#version 330 core\nuniform float weights[3];\n",
      "#version 330 core\n#define NR_POINT_LIGHTS 4\nconst int N = 2;\nstruct P { vec3 position; };\n"
      "uniform P pointLights[NR_POINT_LIGHTS];\nuniform vec3 spots[N];\nuniform P[5] others;\n"
      "// uniform P commented[9];\nuniform vec3 unknown[M];\n");
  ASSERT_EQ(a.count("weights"), 1u);
  EXPECT_EQ(a.at("weights").size, 3);
  EXPECT_EQ(a.at("pointLights").size, 4);
  EXPECT_EQ(a.at("pointLights").written, "NR_POINT_LIGHTS");
  EXPECT_EQ(a.at("spots").size, 2);
  EXPECT_EQ(a.at("others").size, 5);
  EXPECT_EQ(a.count("commented"), 0u);
  EXPECT_EQ(a.count("unknown"), 0u);
}

}  // namespace
