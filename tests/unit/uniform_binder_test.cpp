// bind_uniforms as pure data: active uniforms built by hand, values as the case
// loader makes them. Checks what each uniform gets and every diagnostic.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "render/uniform_binder.h"
#include "test_util.h"

using namespace sc;
using sc_test::dump;

namespace {

using K = UniformValue::Scalar;
const char* kCase = "cases/x.yaml";
const char* kProgram = "shaders/x.frag";

ActiveUniform active(const std::string& name, const std::string& type, int array_size = 1) {
  return ActiveUniform{name, glsl::type_from_name(type), array_size};
}

// A value as the loader builds it: numbers are integers when whole unless `kind` says otherwise.
UniformValue value(const std::string& name, std::vector<double> vals, int outer, int inner = 0, int line = 7,
                   int column = 5) {
  UniformValue v;
  v.name = name;
  v.values = std::move(vals);
  for (double x : v.values) v.kinds.push_back(x == static_cast<long long>(x) ? K::integer : K::number);
  v.outer = outer;
  v.inner = inner;
  v.pos = {line, column};
  v.key_path = "uniforms." + name;
  return v;
}
UniformValue scalar(const std::string& name, double x, int line = 7, int column = 5) {
  return value(name, {x}, 0, 0, line, column);
}
UniformValue vec(const std::string& name, std::vector<double> xs, int line = 7, int column = 5) {
  int n = static_cast<int>(xs.size());
  return value(name, std::move(xs), n, 0, line, column);
}
UniformValue with_kinds(UniformValue v, std::vector<K> kinds) {
  v.kinds = std::move(kinds);
  return v;
}
// Columns, each a list of rows.
UniformValue matrix(const std::string& name, const std::vector<std::vector<double>>& cols, int line = 7,
                    int column = 5) {
  std::vector<double> flat;
  for (const auto& c : cols) flat.insert(flat.end(), c.begin(), c.end());
  return value(name, flat, static_cast<int>(cols.size()), static_cast<int>(cols[0].size()), line, column);
}

Binding bind_all(const std::vector<ActiveUniform>& a, const std::vector<UniformValue>& v,
             const BuiltinUniforms& b = BuiltinUniforms{}) {
  return bind_uniforms(a, v, b, kCase, kProgram);
}

const UniformSetting* setting(const Binding& b, const std::string& name) {
  for (const auto& s : b.settings)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<const Diagnostic*> with_rule(const Binding& b, const std::string& rule) {
  std::vector<const Diagnostic*> out;
  for (const auto& d : b.diagnostics)
    if (d.rule == rule) out.push_back(&d);
  return out;
}

// Binds one value to one active uniform and expects no diagnostics and `want`.
void expect_binds(const std::string& type, const UniformValue& v, const std::vector<double>& want,
                  int array_size = 1, const std::string& active_name = "u") {
  SCOPED_TRACE(type + " <- " + v.name);
  Binding b = bind_all({active(active_name, type, array_size)}, {v});
  EXPECT_TRUE(b.diagnostics.empty()) << dump(b.diagnostics);
  ASSERT_EQ(b.settings.size(), 1u);
  const UniformSetting& s = b.settings[0];
  EXPECT_EQ(s.name, active_name);
  EXPECT_EQ(glsl::type_name(s.type), type);
  EXPECT_EQ(s.count, array_size);
  EXPECT_EQ(s.values, want);
}

// Binding `v` to a `type` uniform gives exactly one uniform-type error at v's
// position whose message contains `fragment`; the uniform is left at zeros.
void expect_type_error(const std::string& type, const UniformValue& v, const std::string& fragment,
                       int array_size = 1, const std::string& active_name = "u") {
  SCOPED_TRACE(type + " <- " + v.name);
  Binding b = bind_all({active(active_name, type, array_size)}, {v});
  auto errs = with_rule(b, "uniform-type");
  ASSERT_EQ(errs.size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(sc_test::count_severity(b.diagnostics, Severity::error), 1) << dump(b.diagnostics);
  const Diagnostic& d = *errs[0];
  EXPECT_EQ(d.severity, Severity::error);
  EXPECT_EQ(d.file, kCase);
  EXPECT_EQ(d.line, v.pos.line);
  EXPECT_EQ(d.column, v.pos.column);
  EXPECT_EQ(d.message.rfind(v.key_path + ": ", 0), 0u) << d.message;
  EXPECT_NE(d.message.find(fragment), std::string::npos) << d.message;
  ASSERT_EQ(b.settings.size(), 1u);
  EXPECT_TRUE(std::all_of(b.settings[0].values.begin(), b.settings[0].values.end(), [](double x) { return x == 0; }));
}

// ---------------------------------------------------------------- glsl::type_from_name

TEST(GlslType, FromName) {
  using glsl::BaseType;
  struct Want {
    const char* name;
    BaseType base;
    int rows, cols;
  };
  for (const Want& w : std::vector<Want>{{"float", BaseType::float_, 1, 1}, {"int", BaseType::int_, 1, 1},
                                         {"uint", BaseType::uint_, 1, 1},   {"bool", BaseType::bool_, 1, 1},
                                         {"vec2", BaseType::float_, 2, 1},  {"vec4", BaseType::float_, 4, 1},
                                         {"ivec3", BaseType::int_, 3, 1},   {"uvec2", BaseType::uint_, 2, 1},
                                         {"bvec4", BaseType::bool_, 4, 1},  {"mat2", BaseType::float_, 2, 2},
                                         {"mat3", BaseType::float_, 3, 3},  {"mat4", BaseType::float_, 4, 4}}) {
    glsl::Type t = glsl::type_from_name(w.name);
    EXPECT_EQ(t.base, w.base) << w.name;
    EXPECT_EQ(t.rows, w.rows) << w.name;
    EXPECT_EQ(t.cols, w.cols) << w.name;
    EXPECT_EQ(glsl::type_name(t), w.name);
    EXPECT_TRUE(case_settable(t)) << w.name;
  }
  EXPECT_EQ(glsl::type_from_name("sampler2D").base, BaseType::sampler);
  EXPECT_FALSE(case_settable(glsl::type_from_name("sampler2D")));
  EXPECT_EQ(glsl::type_from_name("vec5").base, BaseType::error);
  EXPECT_EQ(glsl::type_name(glsl::type_from_name("vec5")), "vec5");  // kept for messages
  EXPECT_FALSE(case_settable(glsl::type_from_name("vec5")));
  EXPECT_FALSE(case_settable(glsl::type_from_name("dvec3")));
}

// The one GL-enum table the renderer and the linter both read: every non-square matrix
// among them (glslang and GL report mat2x3 as 0x8B65), samplers by their GLSL names.
TEST(GlslType, FromGlEnum) {
  EXPECT_EQ(glsl::type_name(glsl::type_from_gl_enum(0x8B51)), "vec3");
  const std::pair<unsigned, const char*> matrices[] = {{0x8B65, "mat2x3"}, {0x8B66, "mat2x4"}, {0x8B67, "mat3x2"},
                                                       {0x8B68, "mat3x4"}, {0x8B69, "mat4x2"}, {0x8B6A, "mat4x3"}};
  for (const auto& [e, name] : matrices) {
    glsl::Type t = glsl::type_from_gl_enum(e);
    EXPECT_EQ(glsl::type_name(t), name);
    EXPECT_TRUE(t.is_matrix()) << name;
    EXPECT_TRUE(case_settable(t)) << name;
  }
  EXPECT_EQ(glsl::type_from_gl_enum(0x8B5E).base, glsl::BaseType::sampler);
  EXPECT_EQ(glsl::type_from_gl_enum(0x8B60).name, "samplerCube");
  EXPECT_EQ(glsl::type_from_gl_enum(0x8DCA).name, "isampler2D");
  EXPECT_STREQ(glsl::gl_enum_type_name(0x9051), "");  // an image type: not in the table
  EXPECT_EQ(glsl::type_from_gl_enum(0x9051).base, glsl::BaseType::error);
  EXPECT_EQ(glsl::type_from_gl_enum(0x9051).name, "an unsupported type (GL 0x9051)");
}

// ---------------------------------------------------------------- every supported type

TEST(UniformBinder, Scalars) {
  expect_binds("float", scalar("u", 0.25), {0.25});
  expect_binds("float", scalar("u", 3), {3});  // an integer token is fine for a float
  expect_binds("int", scalar("u", -7), {-7});
  expect_binds("uint", scalar("u", 4000000000.0), {4000000000.0});
  expect_binds("bool", with_kinds(scalar("u", 1), {K::boolean}), {1});
  expect_binds("bool", with_kinds(scalar("u", 0), {K::boolean}), {0});
  expect_binds("bool", scalar("u", 1), {1});  // 0/1 are accepted for bools
}

TEST(UniformBinder, FloatVectors) {
  expect_binds("vec2", vec("u", {0.5, 1}), {0.5, 1});
  expect_binds("vec3", vec("u", {1, 0.5, 0.31}), {1, 0.5, 0.31});
  expect_binds("vec4", vec("u", {1, 2, 3, 4}), {1, 2, 3, 4});
}

TEST(UniformBinder, IntUintBoolVectors) {
  expect_binds("ivec2", vec("u", {-1, 2}), {-1, 2});
  expect_binds("ivec3", vec("u", {1, 2, 3}), {1, 2, 3});
  expect_binds("ivec4", vec("u", {1, 2, 3, -4}), {1, 2, 3, -4});
  expect_binds("uvec2", vec("u", {0, 2}), {0, 2});
  expect_binds("uvec3", vec("u", {1, 2, 3}), {1, 2, 3});
  expect_binds("uvec4", vec("u", {1, 2, 3, 4}), {1, 2, 3, 4});
  expect_binds("bvec2", with_kinds(vec("u", {1, 0}), {K::boolean, K::boolean}), {1, 0});
  expect_binds("bvec3", with_kinds(vec("u", {1, 0, 1}), {K::boolean, K::boolean, K::boolean}), {1, 0, 1});
  expect_binds("bvec4", vec("u", {0, 1, 1, 0}), {0, 1, 1, 0});
}

TEST(UniformBinder, MatricesKeepColumnOrder) {
  expect_binds("mat2", matrix("u", {{1, 2}, {3, 4}}), {1, 2, 3, 4});
  expect_binds("mat3", matrix("u", {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}), {1, 2, 3, 4, 5, 6, 7, 8, 9});
  expect_binds("mat4", matrix("u", {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}}),
               {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
}

TEST(UniformBinder, StructMember) {
  Binding b = bind_all({active("material.ambient", "vec3"), active("material.shininess", "float")},
                   {vec("material.ambient", {0.1, 0.2, 0.3}), scalar("material.shininess", 32)});
  EXPECT_TRUE(b.diagnostics.empty()) << dump(b.diagnostics);
  ASSERT_EQ(b.settings.size(), 2u);
  EXPECT_EQ(b.settings[0].name, "material.ambient");
  EXPECT_EQ(b.settings[0].values, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(b.settings[1].name, "material.shininess");
  EXPECT_EQ(b.settings[1].values, (std::vector<double>{32}));
}

TEST(UniformBinder, WholeArray) {
  expect_binds("float", vec("weights", {1, 2, 3}), {1, 2, 3}, 3, "weights[0]");
  // A whole array of vectors is a list of lists.
  expect_binds("vec3", matrix("colors", {{1, 0, 0}, {0, 1, 0}}), {1, 0, 0, 0, 1, 0}, 2, "colors[0]");
}

TEST(UniformBinder, SingleArrayElements) {
  Binding b = bind_all({active("weights[0]", "float", 3)}, {scalar("weights[1]", 5), scalar("weights[2]", 6)});
  EXPECT_TRUE(b.diagnostics.empty()) << dump(b.diagnostics);
  ASSERT_EQ(b.settings.size(), 1u);
  EXPECT_EQ(b.settings[0].name, "weights[0]");
  EXPECT_EQ(b.settings[0].count, 3);
  EXPECT_EQ(b.settings[0].values, (std::vector<double>{0, 5, 6}));

  // Element 0 by its GL name, and a vector element.
  expect_binds("float", scalar("weights[0]", 9), {9, 0, 0}, 3, "weights[0]");
  expect_binds("vec2", vec("offsets[1]", {3, 4}), {0, 0, 3, 4}, 2, "offsets[0]");
}

TEST(UniformBinder, ArrayOfStructs) {
  Binding b = bind_all({active("lights[0].position", "vec3"), active("lights[1].position", "vec3"),
                    active("lights[1].color", "vec3")},
                   {vec("lights[1].position", {4, 5, 6}), vec("lights[0].position", {1, 2, 3}),
                    vec("lights[1].color", {1, 1, 1})});
  EXPECT_TRUE(b.diagnostics.empty()) << dump(b.diagnostics);
  ASSERT_EQ(b.settings.size(), 3u);
  EXPECT_EQ(setting(b, "lights[0].position")->values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(setting(b, "lights[1].position")->values, (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(setting(b, "lights[1].color")->values, (std::vector<double>{1, 1, 1}));
}

// ---------------------------------------------------------------- type mismatches

TEST(UniformBinder, Vec3GivenFourNumbers) {
  expect_type_error("vec3", vec("u", {1, 2, 3, 4}, 12, 9), "a list of 4 numbers");
  expect_type_error("vec3", vec("u", {1, 2}, 12, 9), "needs a list of 3 numbers");
  expect_type_error("vec3", scalar("u", 1), "a single number");
}

TEST(UniformBinder, IntGivenFraction) { expect_type_error("int", scalar("u", 1.5, 3, 11), "not an integer"); }

TEST(UniformBinder, IntGivenFloatToken) {
  // 2.0 is written as a floating-point number: not an int.
  expect_type_error("ivec2", with_kinds(vec("u", {1, 2}), {K::integer, K::number}), "not an integer");
}

TEST(UniformBinder, IntOutOfRange) { expect_type_error("int", scalar("u", 3e9), "out of range"); }

TEST(UniformBinder, UintGivenNegative) { expect_type_error("uint", scalar("u", -1, 4, 2), ">= 0"); }

TEST(UniformBinder, BoolGivenFraction) { expect_type_error("bool", scalar("u", 0.5), "true/false"); }

TEST(UniformBinder, BoolGivenTwo) { expect_type_error("bvec2", vec("u", {1, 2}), "true/false"); }

TEST(UniformBinder, FloatGivenBool) {
  expect_type_error("float", with_kinds(scalar("u", 1), {K::boolean}), "true/false");
  expect_type_error("vec3", with_kinds(vec("u", {1, 0, 1}), {K::number, K::boolean, K::number}), "true/false");
}

TEST(UniformBinder, Mat4GivenFlatList) {
  std::vector<double> flat(16, 0.0);
  expect_type_error("mat4", vec("u", flat, 20, 10), "columns");
  Binding b = bind_all({active("u", "mat4")}, {vec("u", flat)});
  ASSERT_FALSE(b.diagnostics.empty());
  EXPECT_NE(b.diagnostics[0].message.find("list of its columns"), std::string::npos) << b.diagnostics[0].message;
}

TEST(UniformBinder, Mat3GivenMat4) {
  expect_type_error("mat3", matrix("u", {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}), "3 columns");
}

TEST(UniformBinder, WholeArrayOfWrongLength) {
  expect_type_error("float", vec("weights", {1, 2}), "3", 3, "weights[0]");
}

TEST(UniformBinder, IndexOutOfRange) {
  expect_type_error("float", scalar("weights[3]", 1, 9, 3), "out of range", 3, "weights[0]");
}

TEST(UniformBinder, HugeIndexIsOutOfRangeNotACrash) {
  // An index with more digits than an int holds (std::stoi used to throw here).
  expect_type_error("float", scalar("weights[99999999999]", 1, 9, 3), "out of range", 3, "weights[0]");
}

TEST(UniformBinder, SamplerTakesATextureNotANumber) {
  EXPECT_EQ(value_fit_error(scalar("tex", 0), glsl::type_from_name("sampler2D"), 1),
            "the program declares sampler2D, which takes a texture ({texture: PATH} or {generate: ...}; the case "
            "assigns the units), but the case gives a single number");
}

TEST(UniformBinder, ValueFitErrorAcceptsWhatFits) {
  EXPECT_EQ(value_fit_error(vec("u", {1, 2, 3}), glsl::type_from_name("vec3"), 1), "");
  EXPECT_EQ(value_fit_error(vec("u", {1, 2, 3}), glsl::type_from_name("float"), 3), "");
  EXPECT_NE(value_fit_error(vec("u", {1, 2, 3}), glsl::type_from_name("float"), 1), "");
}

// ---------------------------------------------------------------- unused and unbound

TEST(UniformBinder, InactiveValueWarnsWithHint) {
  Binding b = bind_all({active("objectColor", "vec3")}, {vec("objectColor", {1, 1, 1}), vec("objectColour", {1, 0, 0}, 8, 3)});
  auto ws = with_rule(b, "unused-binding");
  ASSERT_EQ(ws.size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(b.diagnostics.size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(ws[0]->severity, Severity::warning);
  EXPECT_EQ(ws[0]->file, kCase);
  EXPECT_EQ(ws[0]->line, 8);
  EXPECT_EQ(ws[0]->column, 3);
  EXPECT_NE(ws[0]->message.find("'objectColour'"), std::string::npos) << ws[0]->message;
  EXPECT_NE(ws[0]->message.find(kProgram), std::string::npos) << ws[0]->message;
  EXPECT_NE(ws[0]->message.find("did you mean 'objectColor'?"), std::string::npos) << ws[0]->message;
  EXPECT_EQ(setting(b, "objectColor")->values, (std::vector<double>{1, 1, 1}));
}

TEST(UniformBinder, InactiveValueFarFromEveryNameHasNoHint) {
  Binding b = bind_all({active("objectColor", "vec3")}, {vec("objectColor", {1, 1, 1}), scalar("zz", 1)});
  auto ws = with_rule(b, "unused-binding");
  ASSERT_EQ(ws.size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(ws[0]->message.find("did you mean"), std::string::npos) << ws[0]->message;
}

TEST(UniformBinder, UnboundUniformWarnsAndIsZero) {
  Binding b = bind_all({active("lightColor", "vec3"), active("m", "mat3"), active("w[0]", "float", 4)}, {});
  auto ws = with_rule(b, "unbound-uniform");
  ASSERT_EQ(ws.size(), 3u) << dump(b.diagnostics);
  EXPECT_EQ(ws[0]->severity, Severity::warning);
  EXPECT_NE(ws[0]->message.find("'lightColor' (vec3)"), std::string::npos) << ws[0]->message;
  EXPECT_NE(ws[0]->message.find(kProgram), std::string::npos) << ws[0]->message;
  EXPECT_NE(ws[2]->message.find("'w'"), std::string::npos) << ws[2]->message;
  ASSERT_EQ(b.settings.size(), 3u);
  EXPECT_EQ(setting(b, "lightColor")->values, (std::vector<double>(3, 0.0)));
  EXPECT_EQ(setting(b, "m")->values, (std::vector<double>(9, 0.0)));
  EXPECT_EQ(setting(b, "w[0]")->values, (std::vector<double>(4, 0.0)));
  EXPECT_EQ(setting(b, "w[0]")->count, 4);
}

TEST(UniformBinder, BadValueLeavesUniformAtZeroWithoutAnUnboundWarningOnTop) {
  Binding b = bind_all({active("u", "vec3")}, {vec("u", {1, 2})});
  EXPECT_EQ(with_rule(b, "uniform-type").size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(with_rule(b, "unused-binding").size(), 0u) << dump(b.diagnostics);
  EXPECT_EQ(setting(b, "u")->values, (std::vector<double>(3, 0.0)));
}

// ---------------------------------------------------------------- builtins

BuiltinUniforms some_builtins() {
  BuiltinUniforms b;
  for (int i = 0; i < 16; ++i) {
    b.model[i] = i + 1;
    b.view[i] = 100 + i;
    b.projection[i] = 200 + i;
  }
  b.view_pos = {0.5, 1.5, 3};
  return b;
}

TEST(UniformBinder, BuiltinsFillUnboundUniforms) {
  BuiltinUniforms bi = some_builtins();
  Binding b = bind_all({active("model", "mat4"), active("view", "mat4"), active("projection", "mat4"),
                    active("viewPos", "vec3")},
                   {}, bi);
  EXPECT_TRUE(b.diagnostics.empty()) << dump(b.diagnostics);
  ASSERT_EQ(b.settings.size(), 4u);
  EXPECT_EQ(setting(b, "model")->values, std::vector<double>(bi.model.begin(), bi.model.end()));
  EXPECT_EQ(setting(b, "view")->values, std::vector<double>(bi.view.begin(), bi.view.end()));
  EXPECT_EQ(setting(b, "projection")->values, std::vector<double>(bi.projection.begin(), bi.projection.end()));
  EXPECT_EQ(setting(b, "viewPos")->values, (std::vector<double>{0.5, 1.5, 3}));
}

TEST(UniformBinder, CaseValueOverridesBuiltins) {
  BuiltinUniforms bi = some_builtins();
  UniformValue model = matrix("model", {{2, 0, 0, 0}, {0, 2, 0, 0}, {0, 0, 2, 0}, {0, 0, 0, 1}});
  Binding b = bind_all({active("model", "mat4"), active("viewPos", "vec3")}, {model, vec("viewPos", {9, 8, 7})}, bi);
  EXPECT_TRUE(b.diagnostics.empty()) << dump(b.diagnostics);
  EXPECT_EQ(setting(b, "model")->values, model.values);
  EXPECT_EQ(setting(b, "viewPos")->values, (std::vector<double>{9, 8, 7}));
}

TEST(UniformBinder, BuiltinNamesWithOtherTypesAreNotFilled) {
  // A shader's own `float model` is not the model matrix.
  Binding b = bind_all({active("model", "float"), active("viewPos", "vec4")}, {}, some_builtins());
  EXPECT_EQ(with_rule(b, "unbound-uniform").size(), 2u) << dump(b.diagnostics);
  EXPECT_EQ(setting(b, "model")->values, (std::vector<double>{0}));
  EXPECT_EQ(setting(b, "viewPos")->values, (std::vector<double>(4, 0.0)));
}

// ---------------------------------------------------------------- reset-to-known-state

TEST(UniformBinder, EveryActiveUniformGetsExactlyOneSetting) {
  std::vector<ActiveUniform> act = {
      active("model", "mat4"),        active("view", "mat4"),      active("projection", "mat4"),
      active("viewPos", "vec3"),      active("objectColor", "vec3"), active("weights[0]", "float", 3),
      active("material.ambient", "vec3"), active("lights[1].position", "vec3"), active("count", "int"),
      active("mask", "uvec2"),        active("flags", "bvec3"),    active("unset", "vec4")};
  std::vector<UniformValue> vals = {
      vec("objectColor", {1, 0.5, 0.31}), vec("weights", {1, 2, 3}), scalar("weights[1]", 7),  // whole, then one
      vec("material.ambient", {0.1, 0.1, 0.1}), vec("lights[1].position", {1, 2, 3}), scalar("count", 2),
      vec("mask", {1, 2}), vec("flags", {1, 0, 1}), vec("nothere", {1, 2, 3})};
  Binding b = bind_all(act, vals, some_builtins());
  ASSERT_EQ(b.settings.size(), act.size()) << dump(b.diagnostics);
  for (size_t i = 0; i < act.size(); ++i) {
    EXPECT_EQ(b.settings[i].name, act[i].name);
    EXPECT_EQ(glsl::type_name(b.settings[i].type), glsl::type_name(act[i].type));
    EXPECT_EQ(b.settings[i].count, act[i].array_size);
    EXPECT_EQ(b.settings[i].values.size(), static_cast<size_t>(act[i].array_size * act[i].type.components()))
        << act[i].name;
  }
  EXPECT_EQ(setting(b, "weights[0]")->values, (std::vector<double>{1, 7, 3}));
  EXPECT_EQ(setting(b, "unset")->values, (std::vector<double>(4, 0.0)));
  EXPECT_EQ(with_rule(b, "unbound-uniform").size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(with_rule(b, "unused-binding").size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(sc_test::count_severity(b.diagnostics, Severity::error), 0) << dump(b.diagnostics);
}

TEST(UniformBinder, SameProgramTwiceGetsTheSameSettingsWhateverCameBefore) {
  // The second case binds nothing: its settings are zeros, not the first case's values.
  std::vector<ActiveUniform> act = {active("objectColor", "vec3"), active("k", "float")};
  Binding first = bind_all(act, {vec("objectColor", {1, 1, 1}), scalar("k", 2)});
  Binding second = bind_all(act, {});
  Binding fresh = bind_all(act, {});
  ASSERT_EQ(second.settings.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(second.settings[i].values, fresh.settings[i].values);
    EXPECT_NE(second.settings[i].values, first.settings[i].values);
  }
}


// ---------------------------------------------------------------- textures and declared arrays

UniformValue texture_value(const std::string& name, int unit, int line = 9) {
  UniformValue v;
  v.name = name;
  v.key_path = "uniforms." + name;
  v.pos = {line, 21};
  TextureSource t;
  t.generator = TextureSource::Generator::solid;
  t.colors = {{1, 1, 1, 1}};
  t.unit = unit;
  t.pos = v.pos;
  v.texture = t;
  return v;
}

TEST(UniformBinder, SamplersGetTheirUnitsAndTextures) {
  Binding b = bind_all({active("material.diffuse", "sampler2D"), active("material.specular", "sampler2D")},
                       {texture_value("material.specular", 1), texture_value("material.diffuse", 0)});
  EXPECT_TRUE(b.diagnostics.empty()) << dump(b.diagnostics);
  ASSERT_EQ(b.samplers.size(), 2u);
  EXPECT_EQ(setting(b, "material.diffuse")->values, (std::vector<double>{0}));
  EXPECT_EQ(setting(b, "material.specular")->values, (std::vector<double>{1}));
  EXPECT_EQ(b.samplers[0].unit, 0);
  EXPECT_EQ(b.samplers[0].value, 1u);  // material.diffuse is values[1]
}

TEST(UniformBinder, ASamplerTheCaseNeverSetsIsAnError) {
  BindContext ctx;
  ctx.uniforms_pos = {4, 3};
  Binding b = bind_uniforms({active("material.specular", "sampler2D")}, {texture_value("material.specularMap", 1)},
                            BuiltinUniforms{}, kCase, kProgram, {}, ctx);
  ASSERT_EQ(with_rule(b, "uniform-type").size(), 1u) << dump(b.diagnostics);
  const Diagnostic& d = *with_rule(b, "uniform-type")[0];
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.column, 3);
  EXPECT_EQ(d.rule, "uniform-type");
  EXPECT_EQ(d.subject, "material.specular");
  EXPECT_EQ(d.message, "'material.specular' (sampler2D) is sampled by shaders/x.frag but the case gives it no texture (it "
                       "would read whatever unit 0 holds): add `material.specular: {texture: PATH}` or `{generate: ...}` "
                       "to the uniforms; the case sets 'material.specularMap': did you mean 'material.specularMap'?");
}

TEST(UniformBinder, TexturesOnlyForSamplersAndSamplersOnlyTextures) {
  Binding b = bind_all({active("material.specular", "vec3"), active("material.diffuse", "sampler2D")},
                       {texture_value("material.specular", 0), scalar("material.diffuse", 0, 8, 21)});
  ASSERT_EQ(with_rule(b, "uniform-type").size(), 2u) << dump(b.diagnostics);
  EXPECT_EQ(with_rule(b, "uniform-type")[0]->message,
            "uniforms.material.specular: the program declares vec3, not a sampler: a texture only fits a sampler2D");
  EXPECT_EQ(with_rule(b, "uniform-type")[0]->line, 9);
  EXPECT_EQ(with_rule(b, "uniform-type")[1]->message,
            "uniforms.material.diffuse: the program declares sampler2D, which takes a texture ({texture: PATH} or "
            "{generate: ...}; the case assigns the units), but the case gives a single number");
  EXPECT_TRUE(b.samplers.empty());
}

TEST(UniformBinder, AnIndexPastTheDeclaredSizeIsAnError) {
  BindContext ctx;
  ctx.arrays["pointLights"] = {4, "NR_POINT_LIGHTS"};
  // GL reports elements 0..2 active (the program's loop stops early): element 3 is a warning, 4 an error.
  Binding b = bind_uniforms({active("pointLights[0].position", "vec3"), active("pointLights[1].position", "vec3"),
                             active("pointLights[2].position", "vec3")},
                            {vec("pointLights[3].position", {1, 2, 3}, 11, 7), vec("pointLights[4].position", {1, 2, 3}, 12, 7)},
                            BuiltinUniforms{}, kCase, kProgram, {}, ctx);
  ASSERT_EQ(with_rule(b, "uniform-type").size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(with_rule(b, "uniform-type")[0]->line, 12);
  EXPECT_EQ(with_rule(b, "uniform-type")[0]->message,
            "uniforms.pointLights[4].position: index 4 is out of range: the program declares "
            "'pointLights[NR_POINT_LIGHTS]' (NR_POINT_LIGHTS = 4), elements 0 to 3");
  auto unused = with_rule(b, "unused-binding");
  ASSERT_EQ(unused.size(), 1u) << dump(b.diagnostics);
  EXPECT_EQ(unused[0]->line, 11);
}

}  // namespace

// ---------------------------------------------------------------- one thing, two names

TEST(UniformBinder, AnAliasBindsTheOtherNameWithoutWarnings) {
  // The handout's Example 23 reads lightPos; the case sets light.position.
  std::vector<std::pair<std::string, std::string>> aliases{{"lightPos", "light.position"}};
  Binding b = bind_uniforms({active("lightPos", "vec3")}, {vec("light.position", {1, 2, 3})}, BuiltinUniforms{}, kCase,
                            kProgram, aliases);
  EXPECT_TRUE(b.diagnostics.empty()) << dump(b.diagnostics);
  EXPECT_EQ(setting(b, "lightPos")->values, (std::vector<double>{1, 2, 3}));
  // Either side may be the shader's.
  Binding c = bind_uniforms({active("light.position", "vec3")}, {vec("lightPos", {4, 5, 6})}, BuiltinUniforms{},
                            kCase, kProgram, aliases);
  EXPECT_TRUE(c.diagnostics.empty()) << dump(c.diagnostics);
  EXPECT_EQ(setting(c, "light.position")->values, (std::vector<double>{4, 5, 6}));
}

TEST(UniformBinder, AnUnboundUniformNamesTheValueItMostLikelyMeans) {
  Binding b = bind_all({active("lightPos", "vec3")}, {vec("light.position", {1, 2, 3})});
  auto ws = with_rule(b, "unbound-uniform");
  ASSERT_EQ(ws.size(), 1u) << dump(b.diagnostics);
  EXPECT_NE(ws[0]->message.find("did you mean 'light.position'?"), std::string::npos) << ws[0]->message;
  auto us = with_rule(b, "unused-binding");
  ASSERT_EQ(us.size(), 1u) << dump(b.diagnostics);
  EXPECT_NE(us[0]->message.find("did you mean 'lightPos'?"), std::string::npos) << us[0]->message;
  EXPECT_TRUE(uniform_names_alike("lightPosition", "lightPos"));
  EXPECT_TRUE(uniform_names_alike("light_pos", "light.position"));
  EXPECT_FALSE(uniform_names_alike("lightPos", "viewPos"));
}
