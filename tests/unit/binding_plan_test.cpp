// plan_bindings as pure data: what each case value and each active uniform comes to, the
// one decision bind_uniforms (run) and lint's case-* rules both report from.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/binding_plan.h"

using namespace sc;

namespace {

using VK = ValueBinding::Kind;
using UK = UniformBinding::Kind;

ActiveUniform active(const std::string& name, const std::string& type, int array_size = 1) {
  return ActiveUniform{name, glsl::type_from_name(type), array_size};
}

UniformValue numbers(const std::string& name, std::vector<double> xs, bool list = true) {
  UniformValue v;
  v.name = name;
  v.outer = list ? static_cast<int>(xs.size()) : 0;
  v.values = std::move(xs);
  v.kinds.assign(v.values.size(), UniformValue::Scalar::number);
  v.key_path = "uniforms." + name;
  return v;
}
UniformValue number(const std::string& name, double x) { return numbers(name, {x}, false); }

TEST(BindingPlan, AnElementByItsIndexSetsThatElement) {
  BindingPlan p = plan_bindings({active("weights[0]", "float", 3)}, {number("weights[1]", 0.5)});
  ASSERT_EQ(p.values.size(), 1u);
  EXPECT_EQ(p.values[0].kind, VK::sets);
  EXPECT_EQ(p.values[0].uniform, 0);
  EXPECT_EQ(p.values[0].element, 1);
  EXPECT_EQ(p.uniforms[0].kind, UK::set);
  EXPECT_EQ(p.uniforms[0].name, "weights");
  EXPECT_EQ(p.uniforms[0].unset_elements, (std::vector<int>{0, 2}));
}

TEST(BindingPlan, ElementZeroByGlsNameIsOneElementLikeTheOthers) {
  BindingPlan p = plan_bindings({active("weights[0]", "float", 3)}, {numbers("weights[0]", {1, 2, 3})});
  EXPECT_EQ(p.values[0].kind, VK::misfit);
  EXPECT_EQ(p.values[0].element, 0);
  EXPECT_EQ(p.values[0].why, "the program declares float, which needs a single number, but the case gives a list of 3 numbers");
  BindingPlan whole = plan_bindings({active("weights[0]", "float", 3)}, {numbers("weights", {1, 2, 3})});
  EXPECT_EQ(whole.values[0].kind, VK::sets);
  EXPECT_EQ(whole.values[0].element, -1);
  EXPECT_TRUE(whole.uniforms[0].unset_elements.empty());
  BindingPlan first = plan_bindings({active("weights[0]", "float", 3)}, {number("weights", 1)});
  EXPECT_EQ(first.values[0].element, 0);
  EXPECT_EQ(first.uniforms[0].unset_elements, (std::vector<int>{1, 2}));
}

TEST(BindingPlan, AnIndexPastTheDeclaredSizeIsReportedOnce) {
  DeclaredArrays arrays;
  arrays["weights"] = {3, "3"};
  BindingPlan p = plan_bindings({active("weights[0]", "float", 3)}, {number("weights[7]", 1)}, {}, arrays);
  EXPECT_EQ(p.values[0].kind, VK::out_of_range);
  EXPECT_EQ(p.values[0].why, "index 7 is out of range: the program declares 'weights[3]', elements 0 to 2");
  EXPECT_EQ(p.uniforms[0].kind, UK::unbound);
}

TEST(BindingPlan, AnElementInsideTheDeclaredSizeThatGlDoesNotReportIsUnused) {
  DeclaredArrays arrays;
  arrays["weights"] = {4, "4"};
  BindingPlan p = plan_bindings({active("weights[0]", "float", 2)}, {number("weights[3]", 1)}, {}, arrays);
  EXPECT_EQ(p.values[0].kind, VK::unused);
  BindingPlan gl_only = plan_bindings({active("weights[0]", "float", 2)}, {number("weights[3]", 1)});
  EXPECT_EQ(gl_only.values[0].kind, VK::out_of_range);
  EXPECT_EQ(gl_only.values[0].why, "index 3 is out of range: 'weights' has 2 elements");
}

TEST(BindingPlan, AnAliasSetsTheUniformAndUsesTheValue) {
  BindingPlan p = plan_bindings({active("lightPos", "vec3")}, {numbers("light.position", {1, 2, 3})},
                                {{"lightPos", "light.position"}});
  EXPECT_EQ(p.values[0].kind, VK::sets);
  EXPECT_TRUE(p.values[0].alias);
  EXPECT_EQ(p.uniforms[0].kind, UK::set);
  EXPECT_EQ(p.uniforms[0].value, 0);
}

TEST(BindingPlan, BuiltinsOnlyOfTheirOwnType) {
  BindingPlan p = plan_bindings({active("model", "mat4"), active("model2", "mat4"), active("viewPos", "vec4"),
                                 active("view", "mat3"), active("viewPos", "vec3")},
                                {});
  EXPECT_EQ(p.uniforms[0].kind, UK::builtin);
  EXPECT_EQ(p.uniforms[1].kind, UK::unbound);
  EXPECT_EQ(p.uniforms[2].kind, UK::unbound);
  EXPECT_EQ(p.uniforms[3].kind, UK::unbound);
  EXPECT_EQ(p.uniforms[4].kind, UK::builtin);
  EXPECT_STREQ(builtin_uniform_type("projection"), "mat4");
  EXPECT_STREQ(builtin_uniform_type("lightPos"), "");
}

TEST(BindingPlan, SamplersAndUnsettableTypes) {
  BindingPlan p = plan_bindings({active("tex", "sampler2D"), active("sky", "samplerCube"), active("d", "dvec3")},
                                {number("tex", 0), numbers("d", {1, 2, 3})});
  EXPECT_EQ(p.values[0].kind, VK::misfit);
  EXPECT_EQ(p.uniforms[0].kind, UK::set);  // the misfit says it
  EXPECT_EQ(p.uniforms[1].kind, UK::no_texture);
  EXPECT_EQ(p.values[1].kind, VK::misfit);
  EXPECT_EQ(p.values[1].why, "uniforms of type dvec3 cannot be set from a case file");
  EXPECT_EQ(p.uniforms[2].kind, UK::not_settable);
}

TEST(BindingPlan, ValueFitErrorWordsCountsAndOffersOnlyWhatFits) {
  EXPECT_EQ(value_fit_error(numbers("b", {1}), glsl::type_from_name("vec3"), 1),
            "the program declares vec3, which needs a list of 3 numbers, but the case gives a list of 1 number");
  // No whole-array form for an array of matrices: shape_fits never takes one.
  EXPECT_EQ(value_fit_error(number("bones", 1), glsl::type_from_name("mat4"), 2),
            "the program declares mat4[2], which needs a list of 4 columns of 4 numbers (one element: an array of "
            "matrices is set element by element), but the case gives a single number");
  UniformValue t = number("count", 1);
  t.kinds = {UniformValue::Scalar::boolean};
  EXPECT_EQ(value_fit_error(t, glsl::type_from_name("int"), 1), "true/false is not an integer (int)");
  EXPECT_EQ(value_fit_error(number("warp", 1), glsl::type_from_name("mat2x3"), 1),
            "the program declares mat2x3, which needs a list of 2 columns of 3 numbers, but the case gives a single "
            "number");
}

TEST(BindingPlan, LikelyUniformPrefersAPluralToAChangedLetter) {
  EXPECT_EQ(likely_uniform("modes", {"model", "view", "mode"}), "mode");
  EXPECT_EQ(likely_uniform("lightPos", {"light.position", "lightColor"}), "light.position");
  EXPECT_EQ(likely_uniform("weight", {"weights", "height"}), "weights");
  // An index says which element, not what it is.
  EXPECT_EQ(likely_uniform("mode[0]", {"model", "mode"}), "mode");
  EXPECT_EQ(likely_uniform("lights.position", {"light.color", "lights[0].position"}), "lights[0].position");
  EXPECT_FALSE(uniform_names_alike("material2.shininess", "material.shininess"));
}

}  // namespace
