// The terms of repairs of mistakes written in students' own forms that a fourth batch of
// submissions, written outside the project, brought (docs/GRADING.md, "Which term a note
// names"): a local of their own that names no term, a factor missing from a term added up in
// one variable, a term added twice, a halfway vector of their own, the vectors of one term's
// statement put back, and a final colour's local bypassed.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "explain_test_util.h"

namespace sc {
namespace {

using namespace test;  // NOLINT: the shared helpers of explain_test_util.h

std::string replaced(std::string t, const std::string& from, const std::string& to) {
  const size_t at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? t : t.replace(at, from.size(), to);
}

// The shipped shader with its main() written as the student did.
std::string with_main(const std::string& shader, const std::string& main) {
  const std::string t = shipped(shader);
  return t.substr(0, t.find("void main")) + "void main()\n{\n" + main + "}\n";
}

// The terms and phrase of the first repair of `student` that makes `op` with `to` in its
// replacement, of `from` when given ({"none"} when there is none).
struct Named {
  Terms terms{"none"};
  std::string phrase;
};
Named fix_by(const std::string& shader, const std::string& student, const std::string& op, const std::string& to,
             const std::string& from = "") {
  ShaderView s(student), r(shipped(shader));
  for (const Repair& rp : make_repairs(s, &r, 1000))
    if (rp.op == op && rp.replacement.find(to) != std::string::npos &&
        (from.empty() || student.compare(rp.begin, rp.end - rp.begin, from) == 0))
      return {repair_terms(rp, false), edit_phrase(student, rp, "here")};
  return {};
}

TEST(RepairTerms, ALocalOfTheStudentsOwnIsWhatItsStatementHolds) {
  // Every input normalized first: `pos` holds the fragment's position.
  std::string pos = replaced(mistake("specular.frag", "    vec3 norm =", "    vec3 pos = normalize(FragPos);\n    vec3 norm ="),
                             "lightPos - FragPos", "lightPos - pos");
  pos = replaced(pos, "viewPos - FragPos", "viewPos - pos");
  EXPECT_EQ(terms_of_fix("specular.frag", pos, false, replaced(pos, "normalize(FragPos)", "(FragPos)")),
            Terms{"position"});
  // The object's colour normalized into a local of its own.
  const std::string colore = mistake("lighting_scene.frag", "    FragColor = vec4(lightColor * objectColor, 1.0);",
                                     "    vec3 colore = normalize(objectColor);\n"
                                     "    FragColor = vec4(lightColor * colore, 1.0);");
  EXPECT_EQ(terms_of_fix("lighting_scene.frag", colore, false, replaced(colore, "normalize(objectColor)", "(objectColor)")),
            Terms{"object-colour"});
}

TEST(RepairTerms, ATermAddedUpInOneVariable) {
  const std::string main =
      "    vec3 n = normalize(Normal);\n"
      "    vec3 l = normalize(light.position - FragPos);\n"
      "    vec3 v = normalize(viewPos - FragPos);\n"
      "    vec3 r = reflect(-l, n);\n"
      "    vec3 result = light.ambient * material.ambient;\n"
      "    result += light.diffuse * max(dot(n, l), 0.0);\n"
      "    result += light.specular * (pow(max(dot(v, r), 0.0), material.shininess) * material.specular);\n"
      "    FragColor = vec4(result, 1.0);\n";
  const std::string student = with_main("materials.frag", main);
  const Named missing =
      fix_by("materials.frag", student, "add-factor", "material.diffuse", "light.diffuse * max(dot(n, l), 0.0)");
  EXPECT_EQ(missing.terms, Terms{"diffuse"});
  EXPECT_EQ(missing.phrase,
            "`light.diffuse * max(dot(n, l), 0.0)` here; with `(light.diffuse * max(dot(n, l), 0.0)) * material.diffuse`");
  // The specular term added a second time.
  const std::string twice = replaced(student, "    FragColor", "    result = result + light.specular * (pow(max(dot(v, r), "
                                                               "0.0), material.shininess) * material.specular);\n    FragColor");
  const Named extra = fix_by("materials.frag", twice, "remove-statement", "", "result = result + light.specular * "
                             "(pow(max(dot(v, r), 0.0), material.shininess) * material.specular);");
  EXPECT_EQ(extra.terms, Terms{"specular"});
}

TEST(RepairTerms, AHalfwayVectorOfTheirOwnIsTheReflection) {
  const std::string blinn = mistake("materials.frag", "    vec3 reflectDir = reflect(-lightDir, norm);\n",
                                    "    vec3 H = normalize(lightDir + viewDir);\n");
  const std::string student = replaced(blinn, "dot(viewDir, reflectDir)", "dot(norm, H)");
  EXPECT_EQ(fix_by("materials.frag", student, "restore-statement", "reflect(").terms, Terms{"reflection"});
}

TEST(RepairTerms, TheVectorsOfOneTermsStatementAreThatTerm) {
  // "The dot product gives the angle": the cosine of it taken. The edit puts back the names of
  // the normal and the light direction, but in the diffuse factor's statement.
  const std::string student = mistake("basic_lighting.frag", "    float diff = max(dot(norm, lightDir), 0.0);",
                                      "    float angolo = dot(norm, lightDir);\n    float diff = max(cos(angolo), 0.0);");
  const Named fix = fix_by("basic_lighting.frag", student, "restore-statement", "dot(norm, lightDir", "cos(angolo");
  EXPECT_EQ(fix.terms, Terms{"diffuse"});
  EXPECT_EQ(fix.phrase, "`cos(angolo)` here; with `dot(norm, lightDir)`");
}

TEST(RepairTerms, ABypassedLocalNamesTheTermsItHolds) {
  // Ambient as a floor under the diffuse factor, kept in a local the final colour uses.
  const std::string floor = with_main(
      "specular.frag",
      "    vec3 norm = normalize(Normal);\n"
      "    vec3 lightDir = normalize(lightPos - FragPos);\n"
      "    float diff = max(dot(norm, lightDir), 0.0);\n"
      "    float ambientStrength = 0.1;\n"
      "    float light = max(diff, ambientStrength);\n"
      "    vec3 ambientDiffuse = light * lightColor;\n"
      "    vec3 viewDir = normalize(viewPos - FragPos);\n"
      "    vec3 reflectDir = reflect(-lightDir, norm);\n"
      "    float spec = pow(max(dot(viewDir, reflectDir), 0.0), 32.0);\n"
      "    vec3 specular = 0.5 * spec * lightColor;\n"
      "    vec3 result = (ambientDiffuse + specular) * objectColor;\n"
      "    FragColor = vec4(result, 1.0);\n");
  const Named bypassed = fix_by("specular.frag", floor, "restore-statement", "ambientStrength", "ambientDiffuse");
  EXPECT_EQ(bypassed.terms, (Terms{"ambient", "diffuse"}));
  EXPECT_EQ(bypassed.phrase, "`ambientDiffuse` here (the mistake is in what `ambientDiffuse` holds); with "
                             "`(ambientStrength * lightColor) + (diff * lightColor)`");
  // The colour written per channel, one channel wrong: the two colours it multiplies.
  const std::string channels = mistake(
      "lighting_scene.frag", "    FragColor = vec4(lightColor * objectColor, 1.0);",
      "    float r = lightColor.r * objectColor.r;\n    float g = lightColor.g * objectColor.g;\n"
      "    float b = lightColor.g * objectColor.b;\n    FragColor = vec4(r, g, b, 1.0);");
  const Named per_channel = fix_by("lighting_scene.frag", channels, "restore-statement", "lightColor * objectColor");
  EXPECT_EQ(per_channel.terms, (Terms{"light-colour", "object-colour"}));
  EXPECT_EQ(per_channel.phrase, "`r, g, b` here (the mistake is in what `r`, `g` or `b` hold); with "
                                "`lightColor * objectColor`");
  // A local that holds the right colour, put in the wrong place (alpha first), is how the output
  // is made.
  const std::string alpha = mistake("lighting_scene.frag", "    FragColor = vec4(lightColor * objectColor, 1.0);",
                                    "    vec3 colour = lightColor * objectColor;\n    FragColor = vec4(1.0, colour);");
  EXPECT_EQ(fix_by("lighting_scene.frag", alpha, "restore-statement", "lightColor * objectColor", "1.0, colour").terms,
            Terms{"output"});
  // A local that holds the three terms multiplied, not added: how the output is put together.
  const std::string product = mistake("materials.frag", "    FragColor = vec4(ambient + diffuse + specular, 1.0);",
                                      "    vec3 result = ambient * diffuse * specular;\n    FragColor = vec4(result, 1.0);");
  EXPECT_EQ(fix_by("materials.frag", product, "restore-statement", "ambient + diffuse + specular", "result").terms,
            Terms{"output"});
  // A constant white bypasses no local: the way the colour is made, as before.
  const std::string white = mistake("lighting_scene.frag", "vec4(lightColor * objectColor, 1.0)", "vec4(1.0)");
  EXPECT_EQ(terms_of_fix("lighting_scene.frag", white, false), Terms{"output"});
}

TEST(RepairTerms, AnUnnormalisedLightVectorInReflectIsTheLightDirection) {
  const std::string student =
      replaced(mistake("materials.frag", "    vec3 lightDir = normalize(light.position - FragPos);",
                       "    vec3 toLight = light.position - FragPos;\n    vec3 lightDir = normalize(toLight);"),
               "reflect(-lightDir, norm)", "reflect(-toLight, norm)");
  // Inside reflect(): the reference's lightDir for the student's unnormalised vector, or it normalized.
  const std::string at = "toLight, norm)";
  for (const char* put : {"lightDir", "normalize(toLight)"}) {
    ShaderView s(student), r(shipped("materials.frag"));
    bool seen = false;
    for (const Repair& rp : make_repairs(s, &r, 1000))
      if (rp.replacement == put && rp.begin == student.find(at)) {
        EXPECT_EQ(repair_terms(rp, false), Terms{"light-direction"}) << put;
        seen = true;
      }
    EXPECT_TRUE(seen) << put;
  }
}

}  // namespace
}  // namespace sc
