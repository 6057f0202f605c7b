// The linter's driver: stages, pairs, includes, suppressions, config, broken pairs.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "lint/compiler.h"
#include "lint/config.h"
#include "lint/frontend/parser.h"
#include "lint/lint.h"
#include "lint/source.h"
#include "lint/stage.h"
#include "lint/suppress.h"

namespace {

using namespace sc;
using namespace sc::lint;

const std::string kMisc = std::string(LINT_TEST_SHADERS) + "/misc";

LintOptions no_config() {
  LintOptions o;
  o.find_config = false;
  return o;
}

// Findings of `rule` (its related notes are part of them).
int count_rule(const LintResult& r, const std::string& rule) {
  int n = 0;
  for (size_t i = 0; i < r.diagnostics.size(); ++i) n += !r.is_related(i) && r.diagnostics[i].rule == rule;
  return n;
}

std::string dump(const LintResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += format(d) + "\n";
  return s;
}

TEST(Stage, FromExtension) {
  Stage s;
  ASSERT_TRUE(stage_from_path("a/phong.vert", s));
  EXPECT_EQ(s, Stage::vertex);
  ASSERT_TRUE(stage_from_path("phong.vs", s));
  EXPECT_EQ(s, Stage::vertex);
  ASSERT_TRUE(stage_from_path("phong.vsh", s));
  EXPECT_EQ(s, Stage::vertex);
  ASSERT_TRUE(stage_from_path("phong.vert.glsl", s));
  EXPECT_EQ(s, Stage::vertex);
  ASSERT_TRUE(stage_from_path("phong.frag", s));
  EXPECT_EQ(s, Stage::fragment);
  ASSERT_TRUE(stage_from_path("phong.fs", s));
  EXPECT_EQ(s, Stage::fragment);
  ASSERT_TRUE(stage_from_path("phong.fsh", s));
  EXPECT_EQ(s, Stage::fragment);
  ASSERT_TRUE(stage_from_path("phong.frag.glsl", s));
  EXPECT_EQ(s, Stage::fragment);
  EXPECT_FALSE(stage_from_path("phong.glsl", s));
  EXPECT_FALSE(stage_from_path("phong.txt", s));
  EXPECT_FALSE(stage_from_path("dir/.vert", s));
  EXPECT_EQ(stage_stem("a/phong.vert.glsl"), "a/phong");
  EXPECT_EQ(stage_stem("a/phong.fs"), "a/phong");
}

TEST(Driver, UnknownStageIsASetupError) {
  Linter l(no_config());
  LintResult r = l.lint_paths({kMisc + "/stage/shader.glsl"});
  EXPECT_TRUE(r.setup_error);
  ASSERT_EQ(count_rule(r, "stage"), 1) << dump(r);
  EXPECT_NE(r.diagnostics[0].message.find("--stage"), std::string::npos);
}

TEST(Driver, StageOverride) {
  LintOptions o = no_config();
  o.stage_override = true;
  o.stage = Stage::fragment;
  Linter l(o);
  LintResult r = l.lint_paths({kMisc + "/stage/shader.glsl"});
  EXPECT_FALSE(r.setup_error);
  EXPECT_TRUE(r.diagnostics.empty()) << dump(r);
}

TEST(Driver, GlslSuffixedPairIsLinkedAndTypoFound) {
  Linter l(no_config());
  LintResult r = l.lint_paths({kMisc + "/stage"});  // shader.glsl has no stage and is skipped in a folder
  EXPECT_FALSE(r.setup_error) << dump(r);
  ASSERT_EQ(count_rule(r, "interface-input-not-written"), 1) << dump(r);
  auto it = std::find_if(r.diagnostics.begin(), r.diagnostics.end(),
                         [](const Diagnostic& d) { return d.rule == "interface-input-not-written"; });
  EXPECT_NE(it->message.find("did you mean 'Color'"), std::string::npos) << it->message;
  EXPECT_EQ(it->severity, Severity::error);
}

TEST(Driver, EveryErrorOfABrokenPairIsReported) {
  Linter l(no_config());
  LintResult r = l.lint_pair(kMisc + "/broken/broken.vert", kMisc + "/broken/broken.frag");
  ASSERT_EQ(count_rule(r, "compile"), 4) << dump(r);
  std::vector<std::pair<std::string, int>> where;
  for (const auto& d : r.diagnostics) where.push_back({d.file.substr(d.file.rfind('/') + 1), d.line});
  std::vector<std::pair<std::string, int>> want{{"broken.vert", 7}, {"broken.vert", 8}, {"broken.frag", 6}, {"broken.frag", 7}};
  EXPECT_EQ(where, want) << dump(r);
  for (const auto& d : r.diagnostics) {
    EXPECT_EQ(d.severity, Severity::error);
    EXPECT_GT(d.column, 0) << format(d);  // the named token's column
    EXPECT_EQ(d.message.find("  "), std::string::npos) << d.message;
  }
  EXPECT_NE(r.diagnostics[0].message.find("'modl'"), std::string::npos);
}

TEST(Driver, SyntaxErrorSkipsTheTreeRulesWithANote) {
  Linter l(no_config());
  LintResult r = l.lint_pair(kMisc + "/syntax/pair.vert", kMisc + "/syntax/pair.frag");
  EXPECT_GE(count_rule(r, "compile"), 1) << dump(r);
  ASSERT_EQ(count_rule(r, "syntax"), 1) << dump(r);
  auto note = std::find_if(r.diagnostics.begin(), r.diagnostics.end(), [](const Diagnostic& d) { return d.rule == "syntax"; });
  EXPECT_EQ(note->severity, Severity::note);
  EXPECT_EQ(note->file, kMisc + "/syntax/pair.frag");
  EXPECT_EQ(note->line, 7);
  EXPECT_EQ(note->column, 22);  // where the parser stopped
  EXPECT_NE(note->message.find("unused-uniform"), std::string::npos) << note->message;
  EXPECT_NE(note->message.find("interface-mismatch"), std::string::npos) << note->message;
  // The vertex shader's tint is read only by the fragment shader, which could not be read
  // whole: no verdict on it, rather than a false "unused".
  EXPECT_EQ(count_rule(r, "unused-uniform"), 0) << dump(r);
  // Alone, the note does not mention the pair rules.
  LintResult alone = l.lint_file(kMisc + "/syntax/pair.frag");
  ASSERT_EQ(count_rule(alone, "syntax"), 1) << dump(alone);
  for (const auto& d : alone.diagnostics) {
    if (d.rule == "syntax") {
      EXPECT_EQ(d.message.find("pair"), std::string::npos) << d.message;
    }
  }
}

TEST(Driver, RelatedLocationsAreNotesAfterTheirFinding) {
  Linter l(no_config());
  const std::string dir = std::string(LINT_TEST_SHADERS) + "/interface-mismatch";
  LintResult r = l.lint_pair(dir + "/fires.vert", dir + "/fires.frag");
  ASSERT_EQ(r.related_to.size(), r.diagnostics.size());
  int notes = 0;
  for (size_t i = 0; i < r.diagnostics.size(); ++i) {
    if (!r.is_related(i)) continue;
    ++notes;
    const Diagnostic& parent = r.diagnostics[static_cast<size_t>(r.related_to[i])];
    EXPECT_EQ(static_cast<size_t>(r.related_to[i]) + 1, i);  // right after it
    EXPECT_EQ(r.diagnostics[i].severity, Severity::note);
    EXPECT_EQ(r.diagnostics[i].rule, parent.rule);
    EXPECT_EQ(r.diagnostics[i].file, dir + "/fires.vert");
    EXPECT_EQ(parent.message.find(".vert:"), std::string::npos) << "no location inside the message: " << parent.message;
  }
  EXPECT_EQ(notes, 2) << dump(r);
}

TEST(Compiler, GlslangLogsWithAndWithoutColumns) {
  StageUnit u;
  u.path = "x.frag";
  load_source_text("x.frag", "#version 330 core\nvoid main() { foo = 1; }\nfloat y =   bar;\n", {}, u.source);
  u.scan = scan_source(u.source.text);
  Diagnostics ds = parse_glslang_log(
      "ERROR: shader:2: 'foo' : undeclared identifier \n"          // glslang 12: the token's column
      "ERROR: shader:3:13: 'bar' : undeclared identifier \n"       // glslang 15 and later: its own
      "WARNING: shader:3: '' : something   padded \n"
      "ERROR: 2 compilation errors.  No code generated.\n",
      u, "compile");
  ASSERT_EQ(ds.size(), 3u);
  EXPECT_EQ(ds[0].line, 2);
  EXPECT_EQ(ds[0].column, 15);
  EXPECT_EQ(ds[0].message, "'foo': undeclared identifier");
  EXPECT_EQ(ds[1].line, 3);
  EXPECT_EQ(ds[1].column, 13);
  EXPECT_EQ(ds[1].message, "'bar': undeclared identifier");
  EXPECT_EQ(ds[2].severity, Severity::warning);
  EXPECT_EQ(ds[2].column, 0);
  EXPECT_EQ(ds[2].message, "'': something padded");
}

TEST(Compiler, GlslangLogsAfterLineDirectives) {
  // glslang numbers lines after `#line N` from N, and names the string S after `#line N S`.
  StageUnit u;
  u.path = "x.frag";
  load_source_text("x.frag",
                   "#version 330 core\nout vec4 c;\n#line 100\nvoid main() {\n  c = vec4(undef1);\n#line 200 7\n"
                   "  c = vec4(undef2);\n}\n",
                   {}, u.source);
  u.scan = scan_source(u.source.text);
  Diagnostics ds = parse_glslang_log(
      "ERROR: shader:101: 'undef1' : undeclared identifier \nERROR: 7:200:12: 'undef2' : undeclared identifier \n", u,
      "compile");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].line, 5);
  EXPECT_EQ(ds[0].column, 12);
  EXPECT_EQ(ds[1].line, 7);
  EXPECT_EQ(ds[1].column, 12);
}

TEST(Driver, IncludesMapFindingsToTheIncludedFile) {
  LintOptions o = no_config();
  o.include_dirs = {kMisc + "/include/lib"};
  Linter l(o);
  LintResult r = l.lint_file(kMisc + "/include/main.frag");
  ASSERT_EQ(r.diagnostics.size(), 2u) << dump(r);
  const Diagnostic* pow = nullptr;
  const Diagnostic* eq = nullptr;
  for (const auto& d : r.diagnostics) {
    if (d.rule == "pow-unclamped-base") pow = &d;
    if (d.rule == "float-equality") eq = &d;
  }
  ASSERT_TRUE(pow && eq) << dump(r);
  EXPECT_EQ(pow->file, kMisc + "/include/lighting.glsl");
  EXPECT_EQ(pow->line, 9);
  EXPECT_EQ(pow->column, 12);
  EXPECT_EQ(eq->file, kMisc + "/include/lib/common.glsl");
  EXPECT_EQ(eq->line, 4);
}

TEST(Driver, MissingIncludeIsAnError) {
  Linter l(no_config());
  LintResult r = l.lint_file(kMisc + "/include/missing.frag");
  ASSERT_EQ(count_rule(r, "include"), 1) << dump(r);
  EXPECT_EQ(r.diagnostics[0].line, 3);
}

TEST(Source, IncludeLineMap) {
  SourceText s;
  load_source_text(kMisc + "/include/main.frag", "#version 330 core\n#include \"lighting.glsl\"\nvoid main() {}\n", {}, s);
  EXPECT_TRUE(s.diagnostics.empty());
  // Line 3 of the expanded text is line 1 of lighting.glsl; main()'s line still maps to line 3.
  Origin o = s.origin(3);
  EXPECT_EQ(s.files[o.file], kMisc + "/include/lighting.glsl");
  EXPECT_EQ(o.line, 1);
  Origin m = s.origin(static_cast<int>(s.origins.size()));
  EXPECT_EQ(m.file, 0);
  EXPECT_EQ(m.line, 3);
}

TEST(Source, GlobalDeclarationsFromTheFrontEnd) {
  const std::string text =
      "#version 330 core\n"
      "layout (location = 0) in vec3 aPos; // c\n"
      "flat out int id, other[2];\n"
      "uniform struct_t material;\n"
      "out Block { vec3 x; } blk;\n"
      "vec3 f(in vec3 a) { return a; }\n";
  ScannedSource s = scan_source(text);
  EXPECT_EQ(s.version, 330);
  EXPECT_EQ(s.profile, "core");
  ASSERT_EQ(s.lexed.comments.size(), 1u);
  EXPECT_EQ(s.lexed.comments[0].line, 2);
  std::unique_ptr<SyntaxTree> tree = parse_glsl(s.lexed, ParseOptions{Stage::vertex, 110, ""});
  EXPECT_TRUE(tree->complete);
  const auto& g = tree->unit.globals;
  ASSERT_EQ(g.size(), 5u);
  EXPECT_EQ(g[0]->name, "aPos");
  EXPECT_EQ(g[0]->loc.line, 2);
  EXPECT_EQ(g[0]->loc.column, 31);
  EXPECT_EQ(g[0]->qualifiers.storage, Storage::in);
  EXPECT_EQ(g[0]->qualifiers.words[0], "layout(location=0)");
  EXPECT_EQ(g[1]->name, "id");
  EXPECT_EQ(g[1]->qualifiers.words[0], "flat");
  EXPECT_EQ(g[1]->qualifiers.interpolation, Interpolation::flat);
  EXPECT_EQ(g[2]->name, "other");
  EXPECT_EQ(type_name(g[2]->type), "int[2]");
  EXPECT_EQ(type_name(g[3]->type), "struct_t");  // an unknown type keeps its spelling
  EXPECT_TRUE(g[4]->is_block());
  EXPECT_EQ(g[4]->name, "blk");
  EXPECT_EQ(g[4]->type.name, "Block");
  ASSERT_EQ(tree->unit.functions.size(), 1u);
  EXPECT_EQ(tree->unit.functions[0]->signature, "f(vec3)");
}

TEST(Source, CommentedOutIncludeIsAComment) {
  SourceText s;
  load_source_text(kMisc + "/include/main.frag",
                   "#version 330 core\n/* #include \"nowhere.glsl\" */\n/*\n#include \"nowhere.glsl\"\n*/\n"
                   "// #include \"nowhere.glsl\"\nvoid main() {}\n",
                   {}, s);
  EXPECT_TRUE(s.diagnostics.empty()) << (s.diagnostics.empty() ? "" : s.diagnostics[0].message);
  EXPECT_EQ(s.origins.size(), 7u);
}

TEST(Suppress, NolintFormsAndCount) {
  Linter l(no_config());
  LintResult r = l.lint_file(kMisc + "/nolint/nolint.frag");
  EXPECT_EQ(r.suppressed, 5) << dump(r);
  ASSERT_EQ(r.diagnostics.size(), 1u) << dump(r);
  EXPECT_EQ(r.diagnostics[0].line, 13);  // NOLINT(float-equality) does not hide pow-unclamped-base
}

TEST(Suppress, CompilerErrorsAreNotSuppressible) {
  Diagnostic d = make_error("x.frag", 1, 1, "compile", "boom");
  EXPECT_FALSE(is_suppressed(d, "foo(); // NOLINT\n"));
  d.rule = "float-equality";
  EXPECT_TRUE(is_suppressed(d, "foo(); // NOLINT\n"));
  EXPECT_TRUE(is_suppressed(d, "foo(); /* NOLINT(float-equality) */\n"));
  EXPECT_FALSE(is_suppressed(d, "foo(); // NOLINT(pow-unclamped-base)\n"));
  EXPECT_FALSE(is_suppressed(d, "foo(); // NOLINTNEXTLINE\n"));
  EXPECT_FALSE(is_suppressed(d, "foo(); NOLINT\n"));  // not in a comment
  d.line = 2;
  EXPECT_TRUE(is_suppressed(d, "// NOLINTNEXTLINE(float-equality)\nfoo();\n"));
  Diagnostic y = make_warning("case.yaml", 1, 3, "case-value-type", "x");
  EXPECT_TRUE(is_suppressed(y, "a: 1 # NOLINT(case-value-type)\n"));
  EXPECT_FALSE(is_suppressed(y, "a: 1 // NOLINT(case-value-type)\n"));
}

TEST(Config, FoundUpwardDisablesAndRaises) {
  Linter l;  // finds tests/lint/shaders/misc/config/.shadercheck-lint.yaml
  LintResult r = l.lint_file(kMisc + "/config/shader.frag");
  ASSERT_EQ(r.diagnostics.size(), 1u) << dump(r);
  EXPECT_EQ(r.diagnostics[0].rule, "pow-unclamped-base");
  EXPECT_EQ(r.diagnostics[0].severity, Severity::error);
  EXPECT_EQ(find_config_upward(kMisc + "/config/shader.frag").substr(0, 1), "/");
  Linter defaults(no_config());
  LintResult d = defaults.lint_file(kMisc + "/config/shader.frag");
  EXPECT_EQ(count_rule(d, "float-equality"), 1) << dump(d);
}

TEST(Config, InvalidConfigIsReported) {
  std::string path = ::testing::TempDir() + "/bad-lint.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("rules:\n  float-equalty: off\n  pow-unclamped-base: loud\nextra: 1\n", f);
  std::fclose(f);
  LintConfig c;
  Diagnostics ds;
  EXPECT_FALSE(load_config(path, c, ds));
  ASSERT_EQ(ds.size(), 3u);
  // Located config-* errors from the case files' YAML reader.
  const Diagnostic* typo = nullptr;
  for (const Diagnostic& d : ds)
    if (d.message.find("did you mean 'float-equality'") != std::string::npos) typo = &d;
  ASSERT_NE(typo, nullptr) << ds[0].message;
  EXPECT_EQ(typo->line, 2);
  EXPECT_EQ(typo->column, 3);
  EXPECT_EQ(typo->rule, "config-unknown-key");
  for (const Diagnostic& d : ds) EXPECT_EQ(d.rule.compare(0, 7, "config-"), 0) << format(d);
  LintOptions o;
  o.config_path = path;
  Linter l(o);
  LintResult r = l.lint_file(kMisc + "/config/shader.frag");
  EXPECT_TRUE(r.setup_error);
}

TEST(Driver, WarningsAreReportedWhenCompilationSucceeds) {
  Linter l(no_config());
  LintResult r = l.lint_file(std::string(LINT_TEST_SHADERS) + "/float-equality/fires.frag");
  EXPECT_FALSE(has_errors(r.diagnostics));
  EXPECT_EQ(count_rule(r, "float-equality"), 18);
  EXPECT_TRUE(fails(r.diagnostics, Severity::warning));
  EXPECT_FALSE(fails(r.diagnostics, Severity::error));
}

TEST(Driver, UnreadableFileOfAPairStillLintsTheOther) {
  Linter l(no_config());
  LintResult r = l.lint_pair(kMisc + "/nope.vert", std::string(LINT_TEST_SHADERS) + "/float-equality/fires.frag");
  EXPECT_TRUE(r.setup_error);
  EXPECT_EQ(count_rule(r, "io"), 1) << dump(r);
  EXPECT_EQ(count_rule(r, "float-equality"), 18) << dump(r);
}

TEST(Driver, ManyPairsInOneLinter) {
  Linter l(no_config());
  for (int i = 0; i < 20; ++i) {
    LintResult r = l.lint_pair(std::string(LINT_TEST_SHADERS) + "/interface-input-not-written/silent.vert",
                               std::string(LINT_TEST_SHADERS) + "/interface-input-not-written/silent.frag");
    ASSERT_TRUE(r.diagnostics.empty()) << dump(r);
  }
}

TEST(Mesa, MergesMesaFindings) {
  std::string config = ::testing::TempDir() + "/mesa-lint.yaml";
  FILE* f = std::fopen(config.c_str(), "w");
  std::fputs("rules:\n  interface-mismatch: off\n", f);
  std::fclose(f);
  LintOptions o;
  o.mesa = true;
  o.config_path = config;
  Linter l(o);
  const std::string dir = std::string(LINT_TEST_SHADERS);
  LintResult r = l.lint_pair(dir + "/interface-mismatch/fires.vert", dir + "/interface-mismatch/fires.frag");
  if (r.setup_error) GTEST_SKIP() << "libOSMesa.so.8 not usable here: " << dump(r);
  // Mesa rejects the type and the interpolation mismatch, located at a declaration.
  EXPECT_GE(count_rule(r, "mesa-link"), 2) << dump(r);
  for (const auto& d : r.diagnostics)
    if (d.rule == "mesa-link") {
      EXPECT_GT(d.line, 0) << format(d);
    }
  // Mesa's columns fill in glslang's errors on the same lines; no duplicates.
  LintResult b = l.lint_pair(kMisc + "/broken/broken.vert", kMisc + "/broken/broken.frag");
  EXPECT_EQ(count_rule(b, "compile"), 4) << dump(b);
  // read-before-write already says what Mesa's "used uninitialized" says.
  LintResult u = l.lint_file(dir + "/read-before-write/fires.frag");
  EXPECT_EQ(count_rule(u, "read-before-write"), 19) << dump(u);
  for (const auto& d : u.diagnostics) EXPECT_EQ(d.message.find("used uninitialized"), std::string::npos) << format(d);
}

}  // namespace
