#include "accuracy/mutator.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace sc {
namespace {

const char* kShader = R"(#version 330 core
struct Material { vec3 ambient; vec3 diffuse; float shininess; };
uniform Material material;
uniform vec3 lightPos;
uniform vec3 viewPos;
in vec3 FragPos;
out vec4 FragColor;
void main()
{
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    float d = max(dot(viewDir, lightDir), 0.0);
    FragColor = vec4(material.ambient + d * material.diffuse, 1.0);
}
)";

std::vector<Mutant> with_op(const std::string& op) {
  std::vector<Mutant> out;
  for (const Mutant& m : make_mutants(kShader))
    if (m.op == op) out.push_back(m);
  return out;
}

bool has(const std::vector<Mutant>& ms, int line, int col, const std::string& before, const std::string& after) {
  return std::any_of(ms.begin(), ms.end(), [&](const Mutant& m) {
    return m.line == line && m.column == col && m.before == before && m.after == after;
  });
}

TEST(Mutator, DropsCallsWithTheirLocation) {
  auto ms = with_op("drop-call");
  EXPECT_TRUE(has(ms, 12, 15, "max(dot(viewDir, lightDir), 0.0)", "(dot(viewDir, lightDir))"));
  EXPECT_TRUE(has(ms, 10, 21, "normalize(lightPos - FragPos)", "(lightPos - FragPos)"));
}

TEST(Mutator, SwapsSubtractionOperands) {
  EXPECT_TRUE(has(with_op("swap-sub"), 10, 31, "lightPos - FragPos", "FragPos - lightPos"));
}

TEST(Mutator, DropsEachTermOfASum) {
  auto ms = with_op("drop-term");
  EXPECT_TRUE(has(ms, 13, 22, "material.ambient + d * material.diffuse", "d * material.diffuse"));
  EXPECT_TRUE(has(ms, 13, 41, "material.ambient + d * material.diffuse", "material.ambient"));
}

TEST(Mutator, SwapsUniformsOfTheSameTypeAndStruct) {
  auto ms = with_op("swap-uniform");
  EXPECT_TRUE(has(ms, 13, 22, "material.ambient", "material.diffuse"));
  EXPECT_TRUE(has(ms, 10, 31, "lightPos", "viewPos"));
  for (const Mutant& m : ms) EXPECT_NE(m.after, "material.shininess") << "a float for a vec3";
  for (const Mutant& m : ms) EXPECT_NE(m.after, "lightPos.x");
}

TEST(Mutator, SwapsDirectionsOnlyWhereTheOtherIsDeclared) {
  auto ms = with_op("swap-direction");
  EXPECT_TRUE(has(ms, 12, 23, "viewDir", "lightDir"));
  EXPECT_TRUE(has(ms, 12, 32, "lightDir", "viewDir"));
  for (const Mutant& m : ms) EXPECT_GE(m.line, 12) << "no direction is used before both are declared";
}

TEST(Mutator, ScalesFloatLiteralsButNotTheVersionOrZero) {
  auto ms = with_op("scale-literal");
  EXPECT_TRUE(has(ms, 13, 63, "1.0", "1.1"));
  EXPECT_TRUE(has(ms, 13, 63, "1.0", "0.9"));
  for (const Mutant& m : ms) {
    EXPECT_NE(m.before, "330");
    EXPECT_NE(m.before, "0.0");
    EXPECT_EQ(m.text.rfind("#version 330 core", 0), 0u);
  }
}

TEST(Mutator, ReflectArgumentsNegatedAndSwapped) {
  std::string src = "void main() { vec3 r = reflect(-l, n); }";
  auto ms = make_mutants(src);
  auto find = [&](const std::string& op, const std::string& after) {
    return std::any_of(ms.begin(), ms.end(), [&](const Mutant& m) { return m.op == op && m.after == after; });
  };
  EXPECT_TRUE(find("negate-arg", "l"));
  EXPECT_TRUE(find("swap-args", "reflect(n, -l)"));
}

TEST(Mutator, EveryMutantIsDistinctAndDiffersFromTheSource) {
  auto ms = make_mutants(kShader);
  ASSERT_GT(ms.size(), 12u);
  std::vector<std::string> texts;
  for (const Mutant& m : ms) {
    EXPECT_NE(m.text, kShader);
    texts.push_back(m.text);
  }
  std::sort(texts.begin(), texts.end());
  EXPECT_EQ(std::unique(texts.begin(), texts.end()), texts.end());
}

TEST(Mutator, CommentsAreNotMutated) {
  auto ms = make_mutants("// max(a, 0.5)\n/* 2.0 - x */ void main() {}\n");
  EXPECT_TRUE(ms.empty());
}

}  // namespace
}  // namespace sc

namespace sc {
namespace {

const char* kPhong = R"(#version 330 core
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform mat4 model;
uniform mat4 view;
in vec3 Normal;
out vec4 FragColor;
void main()
{
    vec3 norm = normalize(Normal);
    float diff = max(dot(norm, vec3(0.0, 0.0, 1.0)), 0.0);
    vec3 diffuse = diff * lightColor;
    float spec = pow(max(dot(norm, vec3(0.0, 1.0, 0.0)), 0.0), 32.0);
    vec3 p = vec3(model * vec4(Normal, 1.0));
    FragColor = vec4((0.1 * lightColor + diffuse + spec * p) * objectColor, 1.0);
}
)";

std::vector<Mutant> phong_op(const std::string& op) {
  std::vector<Mutant> out;
  for (const Mutant& m : make_mutants(kPhong))
    if (m.op == op) out.push_back(m);
  return out;
}

bool has_edit(const std::vector<Mutant>& ms, const std::string& before, const std::string& after) {
  return std::any_of(ms.begin(), ms.end(), [&](const Mutant& m) { return m.before == before && m.after == after; });
}

TEST(MutatorStudentMistakes, DropsAFactor) {
  auto ms = phong_op("drop-factor");
  EXPECT_TRUE(has_edit(ms, "diff * lightColor", "diff"));
  EXPECT_TRUE(has_edit(ms, "diff * lightColor", "lightColor"));
  EXPECT_TRUE(has_edit(ms, "model * vec4(Normal, 1.0)", "vec4(Normal, 1.0)"));
}

TEST(MutatorStudentMistakes, WhiteForAVectorExponentsViewSpaceClampOfTheSum) {
  EXPECT_TRUE(has_edit(phong_op("const-vector"), "lightColor", "vec3(1.0)"));
  auto ex = phong_op("exponent");
  EXPECT_TRUE(has_edit(ex, "32.0", "(32.0) * 2.0"));
  EXPECT_FALSE(has_edit(ex, "32.0", "32.0"));
  EXPECT_TRUE(has_edit(phong_op("view-space"), "", "view * "));
  EXPECT_TRUE(has_edit(phong_op("clamp-sum"), "(0.1 * lightColor + diffuse + spec * p)",
                       "clamp(0.1 * lightColor + diffuse + spec * p, 0.0, 1.0)"));
}

TEST(MutatorStudentMistakes, AnExtraNormalizeCarriesItsProof) {
  auto ms = phong_op("add-normalize");
  ASSERT_FALSE(ms.empty());
  for (const Mutant& m : ms) {
    EXPECT_EQ(m.before, "norm");
    EXPECT_NE(m.equivalence.find("normalize of a unit vector"), std::string::npos) << m.equivalence;
  }
  for (const Mutant& m : make_mutants(kPhong))
    if (m.op != "add-normalize") {
      EXPECT_TRUE(m.equivalence.empty()) << m.op;
    }
}

}  // namespace
}  // namespace sc
