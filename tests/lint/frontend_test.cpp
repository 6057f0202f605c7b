// The linter's GLSL front end (lint/frontend): parsing, name resolution, types,
// constant folding, the preprocessor, recovery, and the limits that keep it safe on
// any input (what a fuzzer will throw at parse_glsl()).
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "lint/ast_util.h"
#include "lint/frontend/ast_dump.h"
#include "lint/frontend/parser.h"

namespace {

using namespace sc;
using namespace sc::lint;

std::unique_ptr<SyntaxTree> parse(const std::string& text, Stage stage = Stage::fragment) {
  ParseOptions options;
  options.stage = stage;
  return parse_glsl(text, options);
}

// The initializer of the (first) variable named `name`, anywhere in the tree.
const Expr* init_of(const SyntaxTree& t, const std::string& name) {
  const Expr* found = nullptr;
  auto look = [&](const Stmt& s) {
    for (const VarInit& v : s.vars)
      if (!found && v.symbol->name == name) found = v.init;
    return !found;
  };
  for (const GlobalDecl& d : t.unit.decls) {
    if (d.vars) look(*d.vars);
    if (d.function && d.function->body) walk_stmts(d.function->body, look);
  }
  return found;
}

std::string type_of(const SyntaxTree& t, const std::string& var) {
  const Expr* e = init_of(t, var);
  return e ? type_name(e->type) : "<no initializer>";
}

double value_of(const SyntaxTree& t, const std::string& var, size_t component = 0) {
  const Expr* e = init_of(t, var);
  if (!e || !e->value || component >= e->value->v.size()) return -12345.0;
  return e->value->v[component];
}

std::string wrap(const std::string& body) { return "#version 330 core\nuniform sampler2D tex;\nuniform sampler2DShadow sh;\nuniform mat4 M;\nuniform mat3x4 N;\nuniform int i;\nvoid main() {\n" + body + "\n}\n"; }

TEST(FrontEnd, ExpressionTypes) {
  auto t = parse(wrap(
      "vec3 v = vec3(1.0);\n"
      "vec4 mv = M * vec4(v, 1.0);\n"
      "vec4 vm = vec4(v, 1.0) * M;\n"
      "vec4 nv = N * v;\n"               // mat3x4 (3 columns, 4 rows) * vec3
      "vec3 wide = max(v, 0.0);\n"
      "float d = dot(v, v);\n"
      "float shadow = texture(sh, v);\n"
      "vec4 colour = texture(tex, v.xy);\n"
      "vec2 sw = v.zx;\n"
      "mat4 mm = M * M;\n"
      "float f = i + 1.5;\n"
      "bool b = v.x < 1.0 ? true : false;\n"
      "ivec2 iv = ivec2(i) / 2;\n"
      "float arr[3] = float[](1.0, 2.0, 3.0);\n"
      "float e = arr[1] + colour.a;\n"
      "int len = arr.length();"));
  ASSERT_TRUE(t->complete) << dump_tree(*t);
  EXPECT_EQ(type_of(*t, "mv"), "vec4");
  EXPECT_EQ(type_of(*t, "vm"), "vec4");
  EXPECT_EQ(type_of(*t, "nv"), "vec4");
  EXPECT_EQ(type_of(*t, "wide"), "vec3");
  EXPECT_EQ(type_of(*t, "d"), "float");
  EXPECT_EQ(type_of(*t, "shadow"), "float");
  EXPECT_EQ(type_of(*t, "colour"), "vec4");
  EXPECT_EQ(type_of(*t, "sw"), "vec2");
  EXPECT_EQ(type_of(*t, "mm"), "mat4");
  EXPECT_EQ(type_of(*t, "f"), "float");
  EXPECT_EQ(type_of(*t, "b"), "bool");
  EXPECT_EQ(type_of(*t, "iv"), "ivec2");
  EXPECT_EQ(type_of(*t, "arr"), "float[3]");
  EXPECT_EQ(type_of(*t, "e"), "float");
  EXPECT_EQ(type_of(*t, "len"), "int");
  // i + 1.5: the int operand is converted implicitly.
  const Expr* f = init_of(*t, "f");
  EXPECT_EQ(f->args[0]->converted_to, BaseType::float_);
}

TEST(FrontEnd, ConstantFolding) {
  auto t = parse(wrap(
      "int half_ = 1 / 2;\n"
      "int neg = -7 / 2;\n"
      "float inf = 1.0 / 0.0;\n"
      "float nan = pow(-2.0, 0.5);\n"
      "vec3 n = normalize(vec3(0.0));\n"
      "const float k = 2.0;\n"
      "float twice = k * 3.0;\n"
      "int wrapped = 2147483647 + 1;\n"
      "uint u = 0u - 1u;\n"
      "int bad = 1 / 0;\n"
      "int shift = 1 << 32;\n"
      "mat2 m = mat2(2.0);\n"
      "vec2 mv = mat2(1.0, 2.0, 3.0, 4.0) * vec2(1.0, 1.0);\n"
      "vec4 parts = vec4(vec2(1.0, 2.0), 3, 4.0);\n"
      "float pick = vec3(1.0, 2.0, 3.0).z;\n"
      "float choose = true ? 4.0 : 5.0;\n"
      "float len = length(vec2(3.0, 4.0));\n"
      "float conv = float(7) / 2.0;\n"
      "bool cmp = 1.0 == 1.0;\n"
      "float notconst = k * float(i);"));
  ASSERT_TRUE(t->complete) << dump_tree(*t);
  EXPECT_EQ(value_of(*t, "half_"), 0);
  EXPECT_EQ(value_of(*t, "neg"), -3);  // truncation toward zero
  EXPECT_TRUE(std::isinf(value_of(*t, "inf")));
  EXPECT_TRUE(std::isnan(value_of(*t, "nan")));
  EXPECT_TRUE(std::isnan(value_of(*t, "n", 2)));
  EXPECT_EQ(value_of(*t, "twice"), 6);
  EXPECT_EQ(value_of(*t, "wrapped"), -2147483648.0);
  EXPECT_EQ(value_of(*t, "u"), 4294967295.0);
  EXPECT_FALSE(init_of(*t, "bad")->value);    // undefined: not folded
  EXPECT_FALSE(init_of(*t, "shift")->value);  // undefined: not folded
  EXPECT_EQ(value_of(*t, "m", 0), 2);
  EXPECT_EQ(value_of(*t, "m", 1), 0);
  EXPECT_EQ(value_of(*t, "m", 3), 2);
  EXPECT_EQ(value_of(*t, "mv", 0), 4);  // column-major: (1 3; 2 4) * (1, 1)
  EXPECT_EQ(value_of(*t, "mv", 1), 6);
  EXPECT_EQ(value_of(*t, "parts", 2), 3);
  EXPECT_EQ(value_of(*t, "pick"), 3);
  EXPECT_EQ(value_of(*t, "choose"), 4);
  EXPECT_EQ(value_of(*t, "len"), 5);
  EXPECT_EQ(value_of(*t, "conv"), 3.5);
  EXPECT_EQ(value_of(*t, "cmp"), 1);
  EXPECT_FALSE(init_of(*t, "notconst")->value);
}

TEST(FrontEnd, LocationsAreOneBased) {
  auto t = parse("#version 330 core\nout vec4 c;\nvoid main()\n{\n    float x = 1.0 / 2.0;\n    c = vec4(pow(x, 2.0));\n}\n");
  ASSERT_TRUE(t->complete);
  const Expr* div = init_of(*t, "x");
  EXPECT_EQ(div->loc.line, 5);
  EXPECT_EQ(div->loc.column, 19);    // the operator
  EXPECT_EQ(div->begin.column, 15);  // the first token of the expression
  const Symbol* c = t->unit.globals[0];
  EXPECT_EQ(c->loc.line, 2);
  EXPECT_EQ(c->loc.column, 10);
  const FunctionDecl* main_fn = t->unit.functions[0];
  EXPECT_EQ(main_fn->loc.line, 3);
  EXPECT_EQ(main_fn->loc.column, 6);
  bool saw_pow = false;
  walk_exprs(t->unit, [&](const Expr& e, const std::vector<const Expr*>&) {
    if (is_builtin_call(e, "pow")) {
      saw_pow = true;
      EXPECT_EQ(e.loc.line, 6);
      EXPECT_EQ(e.loc.column, 14);
    }
    return true;
  });
  EXPECT_TRUE(saw_pow);
}

TEST(FrontEnd, DeclarationsStatementsAndCalls) {
  auto t = parse(
      "#version 330 core\n"
      "struct Light { vec3 position; vec3 colour; };\n"
      "uniform Light lights[4];\n"
      "layout(std140) uniform Matrices { mat4 view; mat4 projection; };\n"
      "in VS_OUT { vec3 FragPos; flat int id; } fs_in;\n"
      "out vec4 FragColor;\n"
      "float shade(vec3 p);\n"
      "float shade(float p) { return p; }\n"
      "void split(in vec3 v, out float a, inout float b) { a = v.x; b += v.y; }\n"
      "float shade(vec3 p) { return length(p); }\n"
      "void main() {\n"
      "  float a, b = 0.0;\n"
      "  split(fs_in.FragPos, a, b);\n"
      "  for (int k = 0; k < 4; ++k) { if (k == 2) continue; else a += shade(lights[k].position); }\n"
      "  int n = 0; while (n < 3) n++; do { n--; } while (n > 0);\n"
      "  switch (fs_in.id) { case 0: a = 1.0; break; default: discard; }\n"
      "  FragColor = view * projection * vec4(a, b, shade(1.0), 1.0);\n"
      "};\n");  // a stray ';' after main: glslang rejects it, the front end does not
  ASSERT_TRUE(t->complete) << dump_tree(*t);
  const TranslationUnit& u = t->unit;
  ASSERT_EQ(u.globals.size(), 4u);
  EXPECT_EQ(type_name(u.globals[0]->type), "Light[4]");
  EXPECT_TRUE(u.globals[1]->is_block());
  EXPECT_EQ(u.globals[1]->name, "");  // anonymous: its members are names at file scope
  EXPECT_EQ(u.globals[2]->type.fields->fields[1].qualifiers.interpolation, Interpolation::flat);
  ASSERT_EQ(function_definitions(u).size(), 4u);
  // Overloads: shade(1.0) and shade(vec3) resolve to different definitions; the prototype
  // is linked to its definition.
  EXPECT_EQ(u.functions[0]->definition, u.functions[3]);
  std::vector<std::string> callees;
  walk_exprs(u, [&](const Expr& e, const std::vector<const Expr*>&) {
    if (e.kind == ExprKind::call && e.call == CallKind::user && e.callee) callees.push_back(e.callee->signature);
    return true;
  });
  EXPECT_EQ(callees, (std::vector<std::string>{"split(vec3,float,float)", "shade(vec3)", "shade(float)"}));
  // Reachability and the arguments a call writes.
  EXPECT_EQ(reachable_functions(u).size(), 4u);
  GlobalUse use = global_use(u);
  EXPECT_TRUE(use.reads("lights"));
  EXPECT_TRUE(use.reads("fs_in"));
  EXPECT_TRUE(use.reads(""));  // the anonymous Matrices block, through view and projection
  EXPECT_TRUE(use.writes("FragColor"));
  EXPECT_FALSE(use.reads("FragColor"));
}

TEST(FrontEnd, Preprocessor) {
  auto t = parse(
      "#version 330 core\n"
      "#define PI 3.14159\n"
      "#define SQUARE(x) ((x) * (x))\n"
      "#define VEC vec3\n"
      "#if defined(PI) && __VERSION__ >= 330\n"
      "const float k = SQUARE(PI);\n"
      "#else\n"
      "this is not GLSL\n"
      "#endif\n"
      "#ifndef PI\n"
      "also not GLSL\n"
      "#elif GL_core_profile\n"
      "VEC v = VEC(1.0);\n"
      "#endif\n"
      "void main() {}\n");
  ASSERT_TRUE(t->complete) << dump_tree(*t);
  EXPECT_NEAR(value_of(*t, "k"), 3.14159 * 3.14159, 1e-9);
  EXPECT_EQ(type_of(*t, "v"), "vec3");
  const Expr* k = init_of(*t, "k");
  EXPECT_EQ(k->loc.line, 6);  // expanded tokens carry the macro's place
  EXPECT_EQ(k->loc.column, 17);
}

TEST(FrontEnd, RecoversFromSyntaxErrors) {
  auto t = parse(
      "#version 330 core\n"
      "out vec4 c;\n"
      "void broken() { float x = 1.0 +; x = (2.0; }\n"
      "void main() { c = vec4(1.0); }\n");
  EXPECT_FALSE(t->complete);
  ASSERT_GE(t->diagnostics.size(), 1u);
  EXPECT_EQ(t->diagnostics[0].line, 3);
  EXPECT_EQ(t->diagnostics[0].column, 32);
  EXPECT_EQ(t->diagnostics[0].rule, "syntax");
  ASSERT_EQ(t->unit.functions.size(), 2u);  // main is still parsed
  EXPECT_EQ(t->unit.functions[1]->name, "main");
  EXPECT_NE(t->unit.functions[1]->body, nullptr);
}

TEST(FrontEnd, DeepNestingGetsADiagnosticNotACrash) {
  std::string sum = "#version 330 core\nout vec4 c;\nvoid main() { float x = 1.0; c = vec4(";
  for (int k = 0; k < 100000; ++k) sum += k ? "+x" : "x";
  sum += "); }\nvoid after() {}\n";
  auto t = parse(sum);
  EXPECT_FALSE(t->complete);
  ASSERT_EQ(t->diagnostics.size(), 1u) << dump_tree(*t);
  EXPECT_EQ(t->diagnostics[0].line, 3);
  EXPECT_GT(t->diagnostics[0].column, 0);
  EXPECT_NE(t->diagnostics[0].message.find("256"), std::string::npos);
  ASSERT_EQ(t->unit.functions.size(), 2u);  // what follows is parsed again
  for (const char* open : {"(", "{", "-", "a[", "f(", "b ? c : "}) {
    std::string deep = "void main() { x = ";
    for (int k = 0; k < 50000; ++k) deep += open;
    deep += "1;}\n";
    auto d = parse(deep);
    EXPECT_FALSE(d->complete) << open;
    EXPECT_LE(d->diagnostics.size(), 3u) << open;
  }
  // Just below the bound is fine.
  std::string ok = "void main() { float x = ";
  for (int k = 0; k < 200; ++k) ok += "(";
  ok += "1.0";
  for (int k = 0; k < 200; ++k) ok += ")";
  ok += "; }\n";
  EXPECT_TRUE(parse(ok)->complete);
}

TEST(FrontEnd, MacroBombsAreBounded) {
  std::string bomb = "#define A0 x\n";
  for (int k = 1; k < 40; ++k)
    bomb += "#define A" + std::to_string(k) + " A" + std::to_string(k - 1) + " A" + std::to_string(k - 1) + "\n";
  bomb += "void main() { A39; }\n";
  auto t = parse(bomb);
  EXPECT_FALSE(t->complete);
  EXPECT_FALSE(t->diagnostics.empty());
  auto self = parse("#define X X + 1\n#define F(a) F(a)\nvoid main() { float y = X; F(2); }\n");
  EXPECT_EQ(self->diagnostics.size(), 0u) << dump_tree(*self);
}

TEST(FrontEnd, AnyInputParsesToAnEnd) {
  std::mt19937 rng(11);
  const std::vector<std::string> words = {
      "{", "}", "(", ")", "[", "]", ";", ",", ".", "=", "+", "*", "?", ":", "-", "++", "<<=", "float", "vec3",
      "mat4", "x", "y", "main", "void", "if", "else", "for", "while", "do", "return", "break", "switch", "case",
      "default", "struct", "uniform", "in", "out", "layout", "(location=0)", "1", "1.0", "0x", "1e", "#define",
      "#if", "#else", "#endif", "#ifdef", "\n", "const", "precision", "highp", "true", "length", "\"", "@"};
  for (int round = 0; round < 300; ++round) {
    std::string s;
    int n = static_cast<int>(rng() % 600);
    for (int k = 0; k < n; ++k) {
      if (round % 3 == 2) s += static_cast<char>(rng() % 256);
      else s += words[rng() % words.size()] + (rng() % 4 ? " " : "\n");
    }
    auto t = parse(s, round % 2 ? Stage::vertex : Stage::fragment);
    // Everything the rules walk must be walkable.
    walk_exprs(t->unit, [](const Expr& e, const std::vector<const Expr*>&) { return e.depth > 0; });
    for (const Diagnostic& d : t->diagnostics) {
      EXPECT_GE(d.line, 1);
      EXPECT_GE(d.column, 1);
    }
  }
  auto big = parse(std::string(200 * 1024, '('));
  EXPECT_FALSE(big->complete);
}

}  // namespace
