// The explainer's parts that need no renderer: reading a student's shader
// (statements, declarations, the pairing with the reference), the repairs that undo
// each mistake operator, the terms they name, and quoting by source offsets. The
// rendered search is tested end to end (tests/accuracy/explain_*.sh,
// explain_accuracy.py).
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <regex>
#include <string>

#include "accuracy/mutator.h"
#include "core/text_util.h"
#include "explain/cause_names.h"
#include "explain/repairs.h"
#include "explain/shader_view.h"
#include "explain_test_util.h"

namespace sc {
namespace {

using namespace test;  // NOLINT: the shared helpers of explain_test_util.h


const char* kStudent = R"(#version 330 core
out vec4 color;
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
void main()
{
	float ambientStrength = 0.8;
	vec3 ambient = ambientStrength * lightColor;
	vec3 N = normalize(Normal);
	vec3 L = normalize(lightPos - FragPos);
	float diff = max(dot(N, L), 0.0);
	vec3 diffuse = diff * lightColor;
	float specularStrength = 0.5;
	vec3 V = normalize(viewPos - FragPos);
	vec3 R = reflect(-L, N);
	float spec = pow(max(dot(V, R), 0.0), 32);
	vec3 specular = specularStrength * spec * lightColor;
	color = vec4((ambient + diffuse) * objectColor, 1.0);
}
)";

TEST(ShaderView, StatementsDeclarationsAndPositions) {
  ShaderView v(kStudent);
  EXPECT_EQ(v.uniforms().size(), 4u);
  EXPECT_EQ(v.outputs().count("color"), 1u);
  EXPECT_EQ(v.locals().at("N"), "vec3");
  EXPECT_EQ(v.locals().at("spec"), "float");
  ASSERT_EQ(v.statements().size(), 12u);
  const Statement& first = v.statements()[0];
  EXPECT_EQ(first.lhs, "ambientStrength");
  EXPECT_EQ(first.type, "float");
  EXPECT_EQ(v.source(first.rhs_first, first.rhs_last), "0.8");
  // A tab is one column, lines are 1-based.
  EXPECT_EQ(v.line_of(v.tokens()[first.rhs_first].begin), 11);
  EXPECT_EQ(v.column_of(v.tokens()[first.rhs_first].begin), 26);
  EXPECT_EQ(v.statements().back().lhs, "color");
  EXPECT_FALSE(v.used().count("specular"));  // computed, never added: the mistake
  EXPECT_TRUE(v.used().count("spec"));
}

TEST(ShaderView, StructMembersAreUniforms) {
  ShaderView v(shipped("materials.frag"));
  EXPECT_EQ(v.uniforms().at("material.shininess"), "float");
  EXPECT_EQ(v.uniforms().at("light.diffuse"), "vec3");
  EXPECT_TRUE(v.used().count("light.position"));
  EXPECT_TRUE(v.used().count("ambient"));
  // A struct's members are neither statements nor uses: `ambient` left out of the sum is unused.
  std::string text = shipped("materials.frag");
  text.replace(text.find("ambient + diffuse + specular"), 28, "diffuse + specular");
  ShaderView w(text);
  EXPECT_FALSE(w.used().count("ambient"));
  for (const Statement& s : w.statements()) EXPECT_NE(s.lhs, "shininess");
}

TEST(Align, PairsTheStudentsNamesWithTheReferences) {
  ShaderView s(kStudent), r(shipped("specular.frag"));
  Alignment a = align(s, r);
  EXPECT_EQ(a.to_reference.at("N"), "norm");
  EXPECT_EQ(a.to_reference.at("L"), "lightDir");
  EXPECT_EQ(a.to_reference.at("V"), "viewDir");
  EXPECT_EQ(a.to_reference.at("R"), "reflectDir");
  EXPECT_EQ(a.to_reference.at("color"), "FragColor");
  // The reference's `result = ...` is done by the student's `color = vec4(...)`.
  for (size_t k = 0; k < r.statements().size(); ++k)
    if (r.statements()[k].lhs == "result") {
      ASSERT_GE(a.student_statement[k], 0);
      EXPECT_EQ(s.statements()[static_cast<size_t>(a.student_statement[k])].lhs, "color");
    }
}


TEST(Repairs, ConstantRestoredInTheStudentsOwnCode) {
  ShaderView s(kStudent), r(shipped("specular.frag"));
  auto rs = make_repairs(s, &r, 500);
  std::string fixed = kStudent;
  fixed.replace(fixed.find("0.8"), 3, "0.1");
  const Repair* rp = find_text(rs, fixed);
  ASSERT_NE(rp, nullptr);
  EXPECT_EQ(std::string(kStudent).substr(rp->begin, rp->end - rp->begin), "0.8");
  EXPECT_EQ(rp->replacement, "0.1");
  EXPECT_EQ(s.line_of(rp->begin), 11);
  EXPECT_EQ(repair_term(*rp, false), "ambient");
}

TEST(Repairs, UnusedTermPutBackInTheStudentsNames) {
  ShaderView s(kStudent), r(shipped("specular.frag"));
  auto rs = make_repairs(s, &r, 500);
  std::string fixed = kStudent;
  fixed.replace(fixed.find("(ambient + diffuse)"), 19, "(ambient + diffuse + specular)");
  const Repair* rp = find_text(rs, fixed);
  ASSERT_NE(rp, nullptr);
  EXPECT_EQ(repair_term(*rp, false), "specular");
}




// The naming conventions of docs/GRADING.md ("Which term a note names").
TEST(RepairTerms, TheWayTheColourIsPutTogetherIsOutput) {
  // A constant white (the lamp's shader), in Example 20 and in Example 23.
  const std::string white20 = mistake("lighting_scene.frag", "lightColor * objectColor, 1.0", "1.0");
  EXPECT_EQ(terms_of_fix("lighting_scene.frag", white20, false), Terms{"output"});
  const std::string white23 = mistake("materials.frag", "ambient + diffuse + specular, 1.0", "1.0");
  EXPECT_EQ(terms_of_fix("materials.frag", white23, false), Terms{"output"});
  // A mix() of the two colours, taken out.
  const std::string mixed =
      mistake("lighting_scene.frag", "lightColor * objectColor", "mix(lightColor, objectColor, 0.5)");
  EXPECT_EQ(terms_of_fix("lighting_scene.frag", mixed, false), Terms{"output"});
  // The specular term added after the product with objectColor, in a statement of its own.
  const std::string later = mistake("specular.frag", "vec3 result = (ambient + diffuse + specular) * objectColor;",
                                    "vec3 result = (ambient + diffuse) * objectColor;\n    result += specular;");
  const std::string fixed =
      mistake("specular.frag", "vec3 result = (ambient + diffuse + specular) * objectColor;",
              "vec3 result = (ambient + diffuse) * objectColor;\n    result += specular * objectColor;");
  EXPECT_EQ(terms_of_fix("specular.frag", later, false, fixed), (Terms{"output", "object-colour"}));
}

TEST(RepairTerms, UnmixMakesAProductOrASum) {
  const std::string student =
      mistake("basic_lighting.frag", "(ambient + diffuse) * objectColor", "mix(ambient + diffuse, objectColor, 0.5)");
  ShaderView s(student), r(shipped("basic_lighting.frag"));
  const auto rs = make_repairs(s, &r, 1000);
  // The product is also the reference's statement put back (the same text: one repair).
  const Repair* product = find_text(rs, shipped("basic_lighting.frag"));
  ASSERT_NE(product, nullptr);
  EXPECT_EQ(repair_term(*product, false), "output");
  const Repair* sum = find_text(
      rs, mistake("basic_lighting.frag", "(ambient + diffuse) * objectColor", "(ambient + diffuse + objectColor)"));
  ASSERT_NE(sum, nullptr);
  EXPECT_EQ(sum->op, "unmix");
  EXPECT_EQ(repair_term(*sum, false), "output");
}

TEST(RepairTerms, TheColourThatBelongs) {
  // objectColor where lightColor belongs in the specular term: the light's colour.
  EXPECT_EQ(terms_of_fix("specular.frag", mistake("specular.frag", "spec * lightColor", "spec * objectColor"), false),
            Terms{"light-colour"});
  // A misspelt or renamed uniform: the term of the one it should be.
  auto renamed = [](const std::string& shader, const std::string& to) {
    std::string text = shipped(shader);
    for (size_t at = 0; (at = text.find("lightPos", at)) != std::string::npos; at += to.size()) text.replace(at, 8, to);
    return text;
  };
  EXPECT_EQ(terms_of_fix("specular.frag", renamed("specular.frag", "lightpos"), false), Terms{"light-direction"});
  EXPECT_EQ(terms_of_fix("basic_lighting.frag", renamed("basic_lighting.frag", "lightPosition"), false),
            Terms{"light-direction"});
  // The light's position used as its direction, in dot() and in reflect().
  const std::string reflected = mistake("specular.frag", "reflect(-lightDir, norm)", "reflect(-lightPos, norm)");
  EXPECT_EQ(terms_of_fix("specular.frag", reflected, false), Terms{"light-direction"});
  const std::string dotted = mistake("basic_lighting.frag", "dot(norm, lightDir)", "dot(norm, normalize(lightPos))");
  const std::string dot_fixed =
      mistake("basic_lighting.frag", "dot(norm, lightDir)", "dot(norm, normalize(lightPos - FragPos))");
  EXPECT_EQ(terms_of_fix("basic_lighting.frag", dotted, false, dot_fixed), Terms{"light-direction"});
}


// Mistakes written in forms of the students' own: a swizzle, a statement too many, a constant
// kept in a macro, pow()'s arguments exchanged, a colour doubled.
TEST(RepairTerms, MistakesInTheStudentsOwnForms) {
  const std::string ref21 = shipped("basic_lighting.frag"), ref22 = shipped("specular.frag");
  // The object's colour with its components reordered.
  const std::string bgr = mistake("basic_lighting.frag", "diffuse) * objectColor", "diffuse) * objectColor.bgr");
  EXPECT_EQ(terms_of_fix("basic_lighting.frag", bgr, false), Terms{"object-colour"});
  EXPECT_EQ(phrase_of_fix("basic_lighting.frag", bgr, ref21), "`objectColor.bgr` here; with `objectColor`");
  // A statement too many: the diffuse factor squared, the object's colour multiplied in twice
  // (the edit takes out the statement, leaving its line's spaces).
  auto without = [](std::string t, const std::string& part) { return t.replace(t.find(part), part.size(), ""); };
  const std::string squared = mistake("basic_lighting.frag", "    vec3 diffuse =", "    diff *= diff;\n    vec3 diffuse =");
  EXPECT_EQ(terms_of_fix("basic_lighting.frag", squared, false, without(squared, "diff *= diff;")), Terms{"diffuse"});
  EXPECT_EQ(phrase_of_fix("basic_lighting.frag", squared, without(squared, "diff *= diff;")),
            "`diff *= diff;` here is one too many; without it");
  const std::string twice = mistake("basic_lighting.frag", "    FragColor =", "    result *= objectColor;\n    FragColor =");
  EXPECT_EQ(terms_of_fix("basic_lighting.frag", twice, false, without(twice, "result *= objectColor;")),
            Terms{"object-colour"});
  // objectColor beside lightColor in the diffuse term: swapped for lightColor it doubles the
  // light, so the one too many is the object's colour.
  const std::string beside = mistake("basic_lighting.frag", "diff * lightColor;", "diff * lightColor * objectColor;");
  EXPECT_EQ(terms_of_fix("basic_lighting.frag", beside, false,
                         mistake("basic_lighting.frag", "diff * lightColor;", "diff * lightColor * lightColor;")),
            Terms{"object-colour"});
  // The specular strength kept in a macro, wrong there.
  std::string defined = without(ref22, "    float specularStrength = 0.5;\n");
  defined.replace(defined.find("specularStrength * spec"), 16, "SPECULAR_STRENGTH");
  auto with_define = [&](const char* value) {
    std::string t = defined;
    t.insert(t.find("void main"), std::string("#define SPECULAR_STRENGTH ") + value + "\n");
    return t;
  };
  EXPECT_EQ(terms_of_fix("specular.frag", with_define("5.0"), false, with_define("0.5")), Terms{"specular"});
  EXPECT_EQ(phrase_of_fix("specular.frag", with_define("5.0"), with_define("0.5")), "`5.0` here; with `0.5`");
  // What was wrapped around the object's colour taken off: the object's colour.
  const std::string wrapped = mistake("basic_lighting.frag", "diffuse) * objectColor", "diffuse) * (vec3(1.0) - objectColor)");
  EXPECT_EQ(terms_of_fix("basic_lighting.frag", wrapped, false), Terms{"object-colour"});
  // A factor too many in a term added up in one variable: that term, not the variable's.
  const std::string summed = mistake("specular.frag", "    vec3 result = (ambient + diffuse + specular) * objectColor;",
                                     "    vec3 result = ambient + diffuse;\n    result += 0.5 * spec * diff * lightColor;\n"
                                     "    result *= objectColor;");
  EXPECT_EQ(terms_of_fix("specular.frag", summed, false,
                         mistake("specular.frag", "    vec3 result = (ambient + diffuse + specular) * objectColor;",
                                 "    vec3 result = ambient + diffuse;\n    result += 0.5 * spec * lightColor;\n"
                                 "    result *= objectColor;")),
            Terms{"specular"});
  // A reflect() of the student's own: what its return statement gets wrong is the reflection.
  auto replaced = [](std::string t, const std::string& from, const std::string& to) {
    return t.replace(t.find(from), from.size(), to);
  };
  const std::string own =
      replaced(mistake("specular.frag", "reflect(-lightDir, norm)", "reflectOwn(lightDir, norm)"), "void main",
               "vec3 reflectOwn(vec3 l, vec3 n) {\n    return 2.0 * dot(n, l) * n - l * 2.0;\n}\nvoid main");
  EXPECT_EQ(terms_of_fix("specular.frag", own, false, replaced(own, "- l * 2.0", "- l")), Terms{"reflection"});
  // pow()'s base and exponent exchanged: the shininess.
  const std::string swapped = mistake("specular.frag", "pow(max(dot(viewDir, reflectDir), 0.0), 32.0)",
                                      "pow(32.0, max(dot(viewDir, reflectDir), 0.0))");
  EXPECT_EQ(terms_of_fix("specular.frag", swapped, false), Terms{"shininess"});
  EXPECT_EQ(phrase_of_fix("specular.frag", swapped, ref22),
            "`32.0, max(dot(viewDir, reflectDir), 0.0)` here; with `max(dot(viewDir, reflectDir), 0.0), 32.0`");
}

TEST(RepairTerms, TheVertexShadersNormalIsNormal) {
  // The view matrix in the normal's statement: the matrices of the position, but the normal is wrong.
  const std::string view_normal = mistake("materials.vert", "mat3(transpose(inverse(model)))", "mat3(view)");
  EXPECT_EQ(terms_of_fix("materials.vert", view_normal, true), Terms{"normal"});
  const std::string object_space =
      mistake("materials.vert", "FragPos = vec3(model * vec4(aPos, 1.0));", "FragPos = aPos;");
  EXPECT_EQ(terms_of_fix("materials.vert", object_space, true), Terms{"position"});
}

TEST(RepairTerms, OneEditPuttingBackTwoTermsNamesBoth) {
  // The specular term and objectColor both missing from the sum: one edit puts both back.
  const std::string both =
      mistake("specular.frag", "(ambient + diffuse + specular) * objectColor", "ambient + diffuse");
  EXPECT_EQ(terms_of_fix("specular.frag", both, false), (Terms{"specular", "object-colour"}));
}

TEST(CauseNames, SwappedColoursNameTheOneThatBelongs) {
  const std::string ref = shipped("specular.frag");
  for (const Mutant& m : make_mutants(ref))
    if (m.op == "swap-uniform" && m.before == "lightColor" && m.after == "objectColor" &&
        m.context.find("specular =") != std::string::npos) {
      EXPECT_EQ(name_cause(m).term, "light-colour") << m.context;
    }
}

// A mistake copied into all three light functions (the multiple-lights program shares
// their lines): one repair makes the same edit in every copy, right after the edit of
// the first copy alone, and gives back the reference.
TEST(Repairs, MistakeCopiedIntoEveryLightFunctionIsUndoneEverywhere) {
  const std::string ref_text = shipped("multiple_lights.frag");
  std::string student = ref_text;
  const std::string right = "light.diffuse * diff * vec3(texture(material.diffuse";
  const std::string wrong = "light.diffuse * diff * vec3(texture(material.specular";
  int copies = 0;
  for (size_t at = student.find(right); at != std::string::npos; at = student.find(right, at + 1), ++copies)
    student.replace(at, right.size(), wrong);
  ASSERT_EQ(copies, 3);
  ShaderView s(student), r(ref_text);
  const std::vector<Repair> repairs = make_repairs(s, &r, 150);
  size_t every = repairs.size();
  for (size_t k = 0; k < repairs.size() && every == repairs.size(); ++k)
    if (repairs[k].text == ref_text) every = k;
  ASSERT_LT(every, 4u);  // among the first repairs: the member name put back
  ASSERT_GE(every, 1u);
  const Repair& fix = repairs[every];
  const Repair& first_copy = repairs[every - 1];  // the same edit, of line 89 alone
  EXPECT_TRUE(first_copy.copies.empty());
  EXPECT_EQ(first_copy.begin, fix.begin);
  EXPECT_EQ(first_copy.replacement, fix.replacement);
  EXPECT_FALSE(fix.one_range);
  ASSERT_EQ(fix.copies.size(), 2u);
  EXPECT_EQ(s.text().substr(fix.begin, fix.end - fix.begin), "specular");
  EXPECT_EQ(s.line_of(fix.begin), 89);
  EXPECT_EQ(s.line_of(fix.copies[0]), 107);
  EXPECT_EQ(s.line_of(fix.copies[1]), 132);
  EXPECT_EQ(edit_phrase(student, fix, "here"),
            "`specular` here and on lines 107 and 132; with `diffuse`");
  // A statement with no copy gets no second repair.
  for (const Repair& x : make_repairs(ShaderView(mistake("specular.frag", "0.1", "0.8")), nullptr, 150))
    EXPECT_TRUE(x.copies.empty()) << x.op;
}

// The directional light left out (`vec3 result = vec3(0.0);`): the reference's declaration of
// `result` pairs with the student's declaration, not with their `result += CalcSpotLight(...)`,
// so the call is put back first, and named as a light left out of the sum.
TEST(Repairs, LightLeftOutOfTheSumIsPutBackAndNamedLights) {
  const std::string ref_text = shipped("multiple_lights.frag");
  const std::string student =
      mistake("multiple_lights.frag", "vec3 result = CalcDirLight(dirLight, norm, viewDir);", "vec3 result = vec3(0.0);");
  ShaderView s(student), r(ref_text);
  const std::vector<Repair> repairs = make_repairs(s, &r, 150);
  ASSERT_FALSE(repairs.empty());
  EXPECT_EQ(repairs[0].text, ref_text);
  EXPECT_EQ(repairs[0].op, "restore-statement");
  EXPECT_EQ(repair_term(repairs[0], false), "lights");
  // The quote is the student's whole call, brackets balanced (it read "`vec3(0.0` here").
  EXPECT_EQ(edit_phrase(student, repairs[0], "here"), "`vec3(0.0)` here; with `CalcDirLight(dirLight, norm, viewDir)`");
  const Repair quoted = as_quoted(student, repairs[0]);
  EXPECT_EQ(student.substr(0, quoted.begin) + quoted.replacement + student.substr(quoted.end), ref_text);
}

// The specular example's inputs, output and uniforms: the head of the students' shaders below.
const char* kSpecularInterface = R"(out vec4 FragColor;
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
)";

// A one-light shader whose Phong model sits in a helper `calcLight(...)`, called once: a wrong
// argument there is not "the lights" (that term is for shaders that sum several lights).
TEST(Repairs, OneLightHelperFunctionIsNotTheLights) {
  const std::string ref_text = shipped("specular.frag");
  const std::string right = std::string("#version 330 core\n") + kSpecularInterface + R"(vec3 calcLight(vec3 source, vec3 norm) {
    vec3 ambient = 0.1 * lightColor;
    vec3 lightDir = normalize(source - FragPos);
    vec3 diffuse = max(dot(norm, lightDir), 0.0) * lightColor;
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    vec3 specular = 0.5 * pow(max(dot(viewDir, reflectDir), 0.0), 32.0) * lightColor;
    return ambient + diffuse + specular;
}
void main() {
    FragColor = vec4(calcLight(lightPos, normalize(Normal)) * objectColor, 1.0);
}
)";
  std::string student = right;
  student.replace(student.find("calcLight(lightPos"), 18, "calcLight(viewPos");
  ShaderView s(student), r(ref_text);
  bool found = false;
  for (const Repair& x : make_repairs(s, &r, 300)) {
    if (x.text != right) continue;
    found = true;
    EXPECT_NE(repair_term(x, false), "lights") << x.op;
  }
  EXPECT_TRUE(found);
}

// An exponent given a name first, globally (`const float SHININESS = 256.0;`) or in a local
// (`float e = 256.0;`), is the shininess wherever pow() uses it; it read "output" (a global
// declaration is no statement of main's, and `e` names no term).
TEST(Repairs, NamedExponentIsTheShininess) {
  const std::string ref_text = shipped("specular.frag");
  const std::string body = std::string("\n") + kSpecularInterface + R"(DECL
void main() {
    LOCAL
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), NAME);
    vec3 result = (0.1 * lightColor + max(dot(norm, lightDir), 0.0) * lightColor + 0.5 * spec * lightColor) * objectColor;
    FragColor = vec4(result, 1.0);
}
)";
  auto student = [&](const std::string& decl, const std::string& local, const std::string& name) {
    std::string t = "#version 330 core" + body;
    t.replace(t.find("DECL"), 4, decl);
    t.replace(t.find("LOCAL"), 5, local);
    t.replace(t.find("NAME"), 4, name);
    return t;
  };
  ShaderView r(ref_text);
  for (const auto& [decl, local, name] : std::vector<std::array<std::string, 3>>{
           {"const float SHININESS = 256.0;", "", "SHININESS"}, {"", "float e = 256.0;", "e"}}) {
    const std::string text = student(decl, local, name);
    ShaderView s(text);
    const size_t at = text.find("256.0");
    bool found = false;
    for (const Repair& x : make_repairs(s, &r, 150)) {
      if (x.begin != at || x.replacement.find("32") != 0) continue;
      found = true;
      EXPECT_EQ(repair_term(x, false), "shininess") << name << " " << x.op;
    }
    EXPECT_TRUE(found) << name;
  }
}

// Every quote a note makes of a repair of a shipped shader's mutant has balanced
// brackets on both sides, is the student's own bytes, and makes the same edit.
TEST(Repairs, QuotesBalanceTheirBrackets) {
  auto balanced = [](const std::string& t) {
    int depth = 0;
    for (char c : t) {
      depth += (c == '(' || c == '[') - (c == ')' || c == ']');
      if (depth < 0) return false;
    }
    return depth == 0;
  };
  int widened = 0, quotes = 0;
  for (const char* name : {"specular.frag", "materials.frag", "lighting_scene.vert", "multiple_lights.frag"}) {
    const std::string ref_text = shipped(name);
    ShaderView ref(ref_text);
    for (const Mutant& m : make_mutants(ref_text)) {
      for (const Repair& r : make_repairs(ShaderView(m.text), &ref, 20)) {
        if (r.op == "insert-statement" || !r.one_range) continue;
        const Repair q = as_quoted(m.text, r);
        ++quotes;
        if (q.begin == r.begin && q.end == r.end) {
          EXPECT_TRUE(balanced(m.text.substr(r.begin, r.end - r.begin)) && balanced(r.replacement)) << name;
          continue;
        }
        ++widened;
        const std::string here = m.text.substr(q.begin, q.end - q.begin);
        EXPECT_TRUE(balanced(here) && balanced(q.replacement)) << name << ": `" << here << "` / `" << q.replacement << "`";
        EXPECT_EQ(m.text.substr(0, q.begin) + q.replacement + m.text.substr(q.end), r.text) << here;
      }
    }
  }
  EXPECT_GT(widened, 0);
  EXPECT_GT(quotes, 1000);
}

// Mistakes inside the light functions and the loop: the parameters (`light`, `normal`) and the
// loop counter are locals, so the reference's code can be put back there, among the first
// candidates (multiple_lights.frag gets 112 in all), with the chapter's term.
TEST(Repairs, LightFunctionParametersAndLoopCounterAreLocals) {
  ShaderView v(shipped("multiple_lights.frag"));
  EXPECT_EQ(v.locals().at("light"), "DirLight");  // the first definition's parameter of that name
  EXPECT_EQ(v.locals().at("normal"), "vec3");
  EXPECT_EQ(v.locals().at("i"), "int");
  const std::string ref_text = shipped("multiple_lights.frag");
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> cases = {
      {"light-direction", {"vec3 lightDir = normalize(-light.direction);", "vec3 lightDir = normalize(light.direction);"}},
      {"lights", {"CalcPointLight(pointLights[i],", "CalcPointLight(pointLights[0],"}},
      {"attenuation", {"light.linear * distance", "light.quadratic * distance"}},
  };
  for (const auto& [term, edit] : cases) {
    std::string student = mistake("multiple_lights.frag", edit.first, edit.second);
    if (term == "attenuation") {  // swapped: the square goes with the linear term
      const size_t q = student.find("light.quadratic * (distance * distance)");
      ASSERT_NE(q, std::string::npos);
      student.replace(q, 15, "light.linear");
    }
    ShaderView s(student), r(ref_text);
    const std::vector<Repair> repairs = make_repairs(s, &r, 56);
    size_t fix = repairs.size();
    for (size_t k = 0; k < repairs.size() && fix == repairs.size(); ++k)
      if (repairs[k].text == ref_text) fix = k;
    ASSERT_LT(fix, repairs.size()) << term;
    EXPECT_EQ(repair_term(repairs[fix], false), term) << repairs[fix].op;
  }
}

// Every mutant of every shipped shader (the mistakes the mutator models) is undone
// by some repair of the mutated text: the repairs are the operators' inverses.
TEST(Repairs, UndoEveryMutatorOperator) {
  std::map<std::string, std::pair<int, int>> per_op;  // op -> (undone, all)
  std::string missed;
  for (const char* name : {"basic_lighting.frag", "specular.frag", "materials.frag", "lighting_scene.frag",
                           "materials.vert", "lighting_scene.vert"}) {
    const std::string ref_text = shipped(name);
    ShaderView ref(ref_text);
    for (const Mutant& m : make_mutants(ref_text)) {
      if (!m.equivalence.empty()) continue;
      ShaderView student(m.text);
      auto rs = make_repairs(student, &ref, 1000);
      auto& [undone, all] = per_op[m.op];
      ++all;
      if (find_text(rs, ref_text)) ++undone;
      else missed += std::string(name) + ": " + m.op + " `" + m.before + "` -> `" + m.after + "`\n";
    }
  }
  for (const auto& [op, n] : per_op) {
    SCOPED_TRACE(op);
    EXPECT_EQ(n.first, n.second) << op << ": " << n.first << " of " << n.second << " undone";
  }
  EXPECT_EQ(missed, "");
}

TEST(Quote, RemovedPartIsTheSourceText) {
  // The phrases issue 18 quotes: cut and glued from tokens before.
  EXPECT_EQ(removed_part("specularStrength * spec", "spec"), "specularStrength");
  EXPECT_EQ(removed_part("specularStrength * spec", "specularStrength"), "spec");
  EXPECT_EQ(removed_part("model * vec4(aPos, 1.0)", "model"), "vec4(aPos, 1.0)");
  EXPECT_EQ(removed_part("ambient + diffuse + specular", "ambient + specular"), "diffuse");
  EXPECT_EQ(code_quote("a\n    + b"), "`a + b`");
}

// Every phrase a mutant of a shipped shader gets quotes only text its shader holds.
TEST(Quote, MutantPhrasesQuoteTheirShaderText) {
  const std::regex quoted("`([^`]*)`");
  for (const char* name : {"basic_lighting.frag", "specular.frag", "materials.frag", "lighting_scene.frag",
                           "specular.vert", "materials.vert", "lighting_scene.vert"}) {
    const std::string text = shipped(name);
    std::string flat;  // the source on one line, as code_quote shows it
    for (char c : text) {
      const char x = c == '\n' || c == '\t' ? ' ' : c;
      if (!(x == ' ' && !flat.empty() && flat.back() == ' ')) flat += x;
    }
    for (const Mutant& m : make_mutants(text)) {
      const CauseName c = name_cause(m);
      EXPECT_EQ(c.phrase.find("ularStrengthspec"), std::string::npos) << c.phrase;
      EXPECT_EQ(c.phrase.find("vec4aPos1.0"), std::string::npos) << c.phrase;
      for (auto it = std::sregex_iterator(c.phrase.begin(), c.phrase.end(), quoted); it != std::sregex_iterator();
           ++it) {
        const std::string q = (*it)[1];
        // The mutant's own replacement text, and what the phrase adds (vec3(1.0), f()) aside.
        if (q == m.after || q == "vec3(1.0)" || q.find("()") != std::string::npos || q == "32.0") continue;
        EXPECT_NE(flat.find(q), std::string::npos) << name << ": " << m.op << ": `" << q << "` in: " << c.phrase;
      }
    }
  }
}

}  // namespace
}  // namespace sc
