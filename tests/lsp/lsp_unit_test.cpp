// The protocol side of `shadercheck lsp` that needs no server: positions in the
// three encodings, edits applied to documents, framing over a pipe, diagnostics
// converted to LSP, hover's uniform names and the quick fixes.
#include <unistd.h>

#include <thread>

#include <gtest/gtest.h>

#include "lsp/code_actions.h"
#include "lsp/documents.h"
#include "lsp/framing.h"
#include "lsp/hover.h"
#include "lsp/lsp_diagnostic.h"
#include "lsp/text_position.h"
#include "lsp/verdict_diagnostics.h"
#include "lsp/verdict_job.h"

using namespace sc;
using namespace sc::lsp;

TEST(LspPosition, CountsUnitsPerEncoding) {
  const std::string line = "a\xC3\xA9\xF0\x9F\x98\x80z";  // a é 😀 z: bytes 1+2+4+1
  EXPECT_EQ(units_in(line, 8, Encoding::utf8), 8u);
  EXPECT_EQ(units_in(line, 8, Encoding::utf16), 5u);  // the emoji is a surrogate pair
  EXPECT_EQ(units_in(line, 8, Encoding::utf32), 4u);
  EXPECT_EQ(bytes_for(line, 2, Encoding::utf16), 3u);   // before the emoji
  EXPECT_EQ(bytes_for(line, 3, Encoding::utf16), 3u);   // inside its surrogate pair: not split
  EXPECT_EQ(bytes_for(line, 4, Encoding::utf16), 7u);
  EXPECT_EQ(bytes_for(line, 5, Encoding::utf16), 8u);
  EXPECT_EQ(bytes_for(line, 99, Encoding::utf16), line.size());  // clamped to the line
  const std::string bad = "\xFF\xC3x";  // invalid bytes count one unit each
  EXPECT_EQ(units_in(bad, 3, Encoding::utf16), 3u);
  EXPECT_EQ(bytes_for(bad, 2, Encoding::utf16), 2u);
}

TEST(LspPosition, LineBreaksOfEveryKind) {
  const std::string text = "one\r\ntwo\rthree\nfour";
  LineIndex idx(text);
  ASSERT_EQ(idx.lines(), 4u);
  EXPECT_EQ(idx.line(text, 1), "two");
  EXPECT_EQ(idx.line(text, 2), "three");
  EXPECT_EQ(idx.line(text, 3), "four");
  EXPECT_EQ(idx.offset(text, 2, 2, Encoding::utf16), text.find("three") + 2);
  EXPECT_EQ(idx.offset(text, 9, 0, Encoding::utf16), text.size());
}

TEST(LspDocuments, IncrementalEdits) {
  Documents docs;
  docs.open("file:///w/a.frag", "glsl", 1, "void main() {\n  x = 1;\n}\n");
  TextChange c;
  c.whole = false;
  c.start = {1, 2};
  c.end = {1, 3};
  c.text = "y\xF0\x9F\x98\x80";
  ASSERT_TRUE(docs.change("file:///w/a.frag", 2, {c}, Encoding::utf16));
  c.start = {1, 5};  // after "  y😀" (2 + 1 + 2 units)
  c.end = {1, 5};
  c.text = "z";
  ASSERT_TRUE(docs.change("file:///w/a.frag", 3, {c}, Encoding::utf16));
  const Document* d = docs.find("file:///w/a.frag");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->text, "void main() {\n  y\xF0\x9F\x98\x80z = 1;\n}\n");
  EXPECT_EQ(d->version, 3);
  ASSERT_TRUE(docs.unsaved().find("/w/a.frag"));
  EXPECT_EQ(*docs.unsaved().find("/w/a.frag"), d->text);
  c.start = {40, 0};  // past the end: clamped, appended
  c.end = {41, 3};
  c.text = "//";
  ASSERT_TRUE(docs.change("file:///w/a.frag", 4, {c}, Encoding::utf16));
  EXPECT_EQ(docs.find("file:///w/a.frag")->text.substr(docs.find("file:///w/a.frag")->text.size() - 2), "//");
  docs.close("file:///w/a.frag");
  EXPECT_FALSE(docs.unsaved().find("/w/a.frag"));
  EXPECT_FALSE(docs.change("file:///w/a.frag", 5, {c}, Encoding::utf16));
}

TEST(LspDocuments, Uris) {
  EXPECT_EQ(path_from_uri("file:///a%20b/c.frag").value_or(""), "/a b/c.frag");
  EXPECT_EQ(path_from_uri("file://localhost/x/../y.vert").value_or(""), "/y.vert");
  EXPECT_FALSE(path_from_uri("untitled:Untitled-1"));
  EXPECT_FALSE(path_from_uri("file://otherhost/x"));
  EXPECT_FALSE(path_from_uri("file:///a%00b"));
  EXPECT_EQ(uri_from_path("/a b/c#.frag"), "file:///a%20b/c%23.frag");
}

namespace {

int pipe_with(const std::string& bytes) {
  int p[2];
  EXPECT_EQ(::pipe(p), 0);
  std::thread([fd = p[1], bytes] {
    write_all(fd, bytes);
    ::close(fd);
  }).detach();
  return p[0];
}

}  // namespace

TEST(LspFraming, MessagesAndMalformedFrames) {
  std::string in = frame("{\"a\":1}") + "Content-Type: x\r\n\r\n" + "Content-Length: 2\r\nX: y\r\n\r\n[]" +
                   "junk\r\n\r\n" + "Content-Length: 99999999999\r\n\r\n" + "Content-Length: 3\r\n\r\nab";
  FrameReader r(pipe_with(in), 1000);
  Frame f = r.next();
  EXPECT_EQ(f.kind, Frame::Kind::message);
  EXPECT_EQ(f.body, "{\"a\":1}");
  f = r.next();
  EXPECT_EQ(f.kind, Frame::Kind::malformed);
  EXPECT_EQ(f.error, "no Content-Length header");
  f = r.next();
  EXPECT_EQ(f.kind, Frame::Kind::message);
  EXPECT_EQ(f.body, "[]");
  f = r.next();
  EXPECT_EQ(f.kind, Frame::Kind::malformed);
  EXPECT_EQ(f.error, "a header line without ':'");
  f = r.next();
  EXPECT_EQ(f.kind, Frame::Kind::malformed);  // too long: skipped to the end of input, never stored
  EXPECT_NE(f.error.find("over the limit"), std::string::npos);
  EXPECT_EQ(r.next().kind, Frame::Kind::end);
  EXPECT_EQ(r.next().kind, Frame::Kind::end);
}

TEST(LspDiagnostic, RangesAndRelatedNotes) {
  LineSource lines = [](const std::string&, int line) -> std::optional<std::string> {
    if (line == 2) return std::string("  x = caf\xC3\xA9 + lightPos;");
    return std::nullopt;
  };
  Finding f{Diagnostic{"/w/a.frag", 2, 15, Severity::warning, "pow-unclamped-base", "msg"},
            {Diagnostic{"/w/a.vert", 3, 1, Severity::note, "pow-unclamped-base", "declared here"}}};
  nlohmann::json j = lsp_diagnostic(f, lines, Encoding::utf16, [](const std::string& p) { return "file://" + p; });
  EXPECT_EQ(j["range"]["start"]["character"], 13);  // byte column 15 is UTF-16 character 13 (é is 2 bytes)
  EXPECT_EQ(j["range"]["end"]["character"], 21);    // the whole name lightPos
  EXPECT_EQ(j["severity"], 2);
  EXPECT_EQ(j["code"], "pow-unclamped-base");
  EXPECT_EQ(j["relatedInformation"][0]["location"]["uri"], "file:///w/a.vert");
  Finding unknown_col{Diagnostic{"/w/a.frag", 2, 0, Severity::error, "compile", "m"}, {}};
  j = lsp_diagnostic(unknown_col, lines, Encoding::utf16, [](const std::string& p) { return p; });
  EXPECT_EQ(j["range"]["start"]["character"], 0);
  EXPECT_EQ(j["range"]["end"]["character"], 22);  // the whole line
  Finding no_line{Diagnostic{"/w/a.frag", 0, 0, Severity::note, "syntax", "m"}, {}};
  j = lsp_diagnostic(no_line, lines, Encoding::utf16, [](const std::string& p) { return p; });
  EXPECT_EQ(j["range"]["start"]["line"], 0);
  EXPECT_EQ(j["severity"], 3);
  EXPECT_EQ(json_text(nlohmann::json("bad \xFF byte")), "\"bad \xEF\xBF\xBD byte\"");
}

TEST(LspHover, DeclaredUniforms) {
  auto names = declared_uniforms(
      "uniform vec3 a, b;\nuniform float w[3];\nuniform Material material;\nlayout(std140) uniform Block { vec3 m; } "
      "inst;\nuniform float k = 1.0;\nvec3 f(vec3 uniformish);\n");
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b", "w", "material", "inst", "k"}));
}

TEST(LspCodeActions, MechanicalFixes) {
  Documents docs;
  const std::string text =
      "#version 330 core\nvoid main() {\n  float s = pow(dot(v, r), 32.0);\n  vec3 d = reflect(normalize(l - p), n);\n"
      "  vec3 n2 = mat3(model) * aNormal;\n  vec4 c = texture2D(t, uv);\n  float c2 = max(dot(n, lightPos - FragPos), 0.0);\n  vec3 l2 = lightPos - FragPos;\n"
      "  float c3 = dot(n, l2);\n  vec3 r2 = reflect(-sunDir, n);\n}\n";
  const Document& d = docs.open("file:///w/a.frag", "glsl", 1, text);
  auto diag = [](const char* code, int line, int ch) {
    return nlohmann::json{{"source", "shadercheck"}, {"code", code},
                          {"range", {{"start", {{"line", line}, {"character", ch}}}, {"end", {{"line", line}, {"character", ch + 1}}}}}};
  };
  nlohmann::json ds = nlohmann::json::array({diag("pow-unclamped-base", 2, 12), diag("reflect-light-direction", 3, 11),
                                             diag("normal-matrix", 4, 12), diag("deprecated-builtin", 5, 11),
                                             diag("float-equality", 2, 2), diag("pow-unclamped-base", 2, 0),
                                             diag("unnormalized-direction", 6, 24), diag("unnormalized-direction", 6, 2),
                                             diag("unnormalized-direction", 8, 20), diag("reflect-light-direction", 9, 12)});
  nlohmann::json acts = fix_actions(d, ds, Encoding::utf16);
  std::vector<std::string> edits;
  for (const auto& a : acts) edits.push_back(a["edit"]["changes"]["file:///w/a.frag"][0]["newText"]);
  EXPECT_EQ(edits, (std::vector<std::string>{"max(dot(v, r), 0.0)", "clamp(dot(v, r), 0.0, 1.0)",
                                             "-normalize(l - p)", "transpose(inverse(model))", "texture",
                                             "normalize(lightPos - FragPos)", "normalize(lightPos - FragPos)",
                                             "normalize(l2)", "sunDir"}));
  EXPECT_TRUE(acts[6]["isPreferred"]);   // where 'l2' is set
  EXPECT_FALSE(acts[7]["isPreferred"]);  // at its use
  EXPECT_EQ(acts[0]["edit"]["changes"]["file:///w/a.frag"][0]["range"]["start"]["character"], 16);
  EXPECT_EQ(acts[0]["edit"]["changes"]["file:///w/a.frag"][0]["range"]["end"]["character"], 25);
}

TEST(LspVerdicts, MainAndJobs) {
  EXPECT_EQ(main_position("#version 330 core\n// void main(\nout vec4 F;\nvoid\nmain() {}\n"), std::make_pair(5, 1));
  CaseJob job;
  job.kind = JobKind::explain;
  job.case_file = "/w/c.yaml";
  job.files.set("/w/a.frag", std::string("x\0y", 3));
  CaseJob back;
  ASSERT_TRUE(decode_job(encode_job(job), back));
  EXPECT_EQ(back.kind, JobKind::explain);
  EXPECT_EQ(back.case_file, "/w/c.yaml");
  ASSERT_TRUE(back.files.find("/w/a.frag"));
  EXPECT_EQ(*back.files.find("/w/a.frag"), std::string("x\0y", 3));
  EXPECT_FALSE(decode_job(encode_job(job).substr(0, 9), back));
  CaseResult r;
  r.name = "specular-highlight";
  r.verdict = Verdict::fail;
  r.message = "4409 pixels differ";
  r.diagnostics.push_back(Diagnostic{"/w/a.frag", 0, 0, Severity::note, "cause-specular", "likely cause (specular): x"});
  nlohmann::json v = verdict_diagnostics(r, "/w/c.yaml", "/w/a.frag", "out vec4 F;\nvoid main() {}\n", Encoding::utf16);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0]["message"], "specular-highlight: FAIL, 4409 pixels differ; likely cause (specular): x");
  EXPECT_EQ(v[0]["range"]["start"]["line"], 1);
  EXPECT_EQ(v[0]["range"]["start"]["character"], 5);
  EXPECT_EQ(v[0]["code"], "fail");
  EXPECT_EQ(v[0]["severity"], 2);
}
