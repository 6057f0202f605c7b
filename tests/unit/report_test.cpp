// JSON and JUnit reports: round trips, structure, counts and escaping.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "run/case_result.h"
#include "report/junit.h"
#include "report/result_json.h"
#include "core/text_util.h"
#include "test_util.h"

using namespace sc;
using json = nlohmann::json;
using sc_test::TempDir;

namespace {

CaseResult full_result() {
  CaseResult r;
  r.name = "specular-highlight";
  r.file = "cases/specular/specular-highlight.yaml";
  r.verdict = Verdict::fail;
  r.message = "15062 pixels differ (allowed 4); max error 0.0313725 at x=80, y=66, channel R";
  r.diagnostics.push_back(make_error("shaders/a.frag", 7, 19, "compile", "`foo' undeclared"));
  r.diagnostics.push_back(make_warning("cases/x.yaml", 0, 0, "unbound-uniform", "'lightColor' (vec3) stays 0"));
  r.diagnostics.push_back(Diagnostic{"", 0, 0, Severity::note, "", "a note \"quoted\" \\ and \n newline"});
  r.metrics.present = true;
  r.metrics.max_error = 0.0313725;
  r.metrics.max_x = 80;
  r.metrics.max_y = 66;
  r.metrics.max_channel = 0;
  r.metrics.failing_pixels = 15062;
  r.metrics.allowed_failing = 4;
  r.metrics.differing_pixels = 15376;
  r.metrics.rmse = 0.0123;
  r.metrics.psnr = 38.2;
  r.metrics.nonfinite_pixels = 0;
  r.phases = {0.1, 6.0, 47.5, 0.2, 1.4, 1.5, 2.9};
  r.time_ms = 61.25;
  r.written = {"out/specular-highlight.png", "out/specular-highlight.diff.png"};
  r.renderer = "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6";
  r.backend = "egl";
  return r;
}

void expect_same(const CaseResult& a, const CaseResult& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.file, b.file);
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.message, b.message);
  ASSERT_EQ(a.diagnostics.size(), b.diagnostics.size());
  for (size_t i = 0; i < a.diagnostics.size(); ++i) {
    const Diagnostic &x = a.diagnostics[i], &y = b.diagnostics[i];
    EXPECT_EQ(x.file, y.file) << i;
    EXPECT_EQ(x.line, y.line) << i;
    EXPECT_EQ(x.column, y.column) << i;
    EXPECT_EQ(x.severity, y.severity) << i;
    EXPECT_EQ(x.rule, y.rule) << i;
    EXPECT_EQ(x.message, y.message) << i;
  }
  const CaseMetrics &m = a.metrics, &n = b.metrics;
  EXPECT_EQ(m.present, n.present);
  if (std::isinf(m.max_error)) EXPECT_TRUE(std::isinf(n.max_error));
  else EXPECT_EQ(m.max_error, n.max_error);
  EXPECT_EQ(m.max_x, n.max_x);
  EXPECT_EQ(m.max_y, n.max_y);
  EXPECT_EQ(m.max_channel, n.max_channel);
  EXPECT_EQ(m.failing_pixels, n.failing_pixels);
  EXPECT_EQ(m.allowed_failing, n.allowed_failing);
  EXPECT_EQ(m.differing_pixels, n.differing_pixels);
  EXPECT_EQ(m.rmse, n.rmse);
  EXPECT_EQ(m.psnr, n.psnr);
  EXPECT_EQ(m.nonfinite_pixels, n.nonfinite_pixels);
  EXPECT_EQ(a.phases.load, b.phases.load);
  EXPECT_EQ(a.phases.build, b.phases.build);
  EXPECT_EQ(a.phases.draw, b.phases.draw);
  EXPECT_EQ(a.phases.readback, b.phases.readback);
  EXPECT_EQ(a.phases.golden, b.phases.golden);
  EXPECT_EQ(a.phases.compare, b.phases.compare);
  EXPECT_EQ(a.phases.write, b.phases.write);
  EXPECT_EQ(a.time_ms, b.time_ms);
  EXPECT_EQ(a.written, b.written);
  EXPECT_EQ(a.renderer, b.renderer);
  EXPECT_EQ(a.backend, b.backend);
}

CaseResult round_trip(const CaseResult& r) {
  std::string text = case_result_to_json(r);
  EXPECT_EQ(text.find('\n'), std::string::npos) << "not one line: " << text;
  CaseResult back;
  std::string err;
  EXPECT_TRUE(case_result_from_json(text, back, err)) << err << "\n" << text;
  return back;
}

// ---------------------------------------------------------------- JSON

TEST(ResultJson, RoundTripOfEveryField) {
  CaseResult r = full_result();
  expect_same(r, round_trip(r));
}

TEST(ResultJson, RoundTripOfEveryVerdict) {
  for (int v = 0; v < 8; ++v) {
    CaseResult r = full_result();
    r.verdict = static_cast<Verdict>(v);
    EXPECT_EQ(round_trip(r).verdict, r.verdict) << verdict_name(r.verdict);
    Verdict parsed;
    EXPECT_TRUE(parse_verdict(verdict_name(r.verdict), parsed));
    EXPECT_EQ(parsed, r.verdict);
  }
  Verdict dummy;
  EXPECT_FALSE(parse_verdict("passed", dummy));
}

TEST(ResultJson, InfinitePsnrIsNull) {
  CaseResult r = full_result();
  r.verdict = Verdict::pass;
  r.metrics.psnr = -1;  // identical images
  r.metrics.rmse = 0;
  json j = json::parse(case_result_to_json(r));
  EXPECT_TRUE(j["metrics"]["psnr"].is_null()) << j.dump();
  expect_same(r, round_trip(r));
}

TEST(ResultJson, InfiniteMaxErrorIsNull) {
  CaseResult r = full_result();
  r.metrics.max_error = std::numeric_limits<double>::infinity();
  std::string text = case_result_to_json(r);
  json j = json::parse(text);  // valid JSON: no bare Infinity
  EXPECT_TRUE(j["metrics"]["max_error"]["value"].is_null()) << text;
  CaseResult back = round_trip(r);
  EXPECT_TRUE(std::isinf(back.metrics.max_error));
  EXPECT_GT(back.metrics.max_error, 0);
  expect_same(r, back);
}

TEST(ResultJson, NoMetricsIsNull) {
  CaseResult r = full_result();
  r.verdict = Verdict::compile_error;
  r.metrics = CaseMetrics{};
  json j = json::parse(case_result_to_json(r));
  EXPECT_TRUE(j["metrics"].is_null());
  CaseResult back = round_trip(r);
  EXPECT_FALSE(back.metrics.present);
}

TEST(ResultJson, FieldNamesOfOneCase) {
  json j = json::parse(case_result_to_json(full_result()));
  EXPECT_EQ(j["name"], "specular-highlight");
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["metrics"]["max_error"]["x"], 80);
  EXPECT_EQ(j["metrics"]["max_error"]["y"], 66);
  EXPECT_EQ(j["metrics"]["max_error"]["channel"], 0);
  EXPECT_EQ(j["metrics"]["failing_pixels"], 15062);
  EXPECT_EQ(j["metrics"]["allowed_failing_pixels"], 4);
  EXPECT_EQ(j["diagnostics"][0]["severity"], "error");
  EXPECT_EQ(j["diagnostics"][0]["line"], 7);
  EXPECT_EQ(j["diagnostics"][1]["severity"], "warning");
  EXPECT_EQ(j["phases_ms"]["draw"], 47.5);
}

TEST(ResultJson, BadInputIsRejectedWithAMessage) {
  CaseResult out;
  std::string err;
  EXPECT_FALSE(case_result_from_json("{not json", out, err));
  EXPECT_FALSE(err.empty());
  err.clear();
  json j = json::parse(case_result_to_json(full_result()));
  j["verdict"] = "weird";
  EXPECT_FALSE(case_result_from_json(j.dump(), out, err));
  EXPECT_FALSE(err.empty());
  err.clear();
  j = json::parse(case_result_to_json(full_result()));
  j.erase("name");
  EXPECT_FALSE(case_result_from_json(j.dump(), out, err));
  EXPECT_FALSE(err.empty());
}

std::vector<CaseResult> mixed_results() {
  std::vector<CaseResult> rs;
  auto add = [&](const std::string& name, Verdict v, double ms) {
    CaseResult r = full_result();
    r.name = name;
    r.file = "cases/" + name + ".yaml";
    r.verdict = v;
    r.time_ms = ms;
    r.message = verdict_name(v);
    if (v == Verdict::pass) r.diagnostics.clear();
    rs.push_back(r);
  };
  add("a", Verdict::pass, 10);
  add("b", Verdict::fail, 20);
  add("c", Verdict::nonfinite, 30);
  add("d", Verdict::compile_error, 40);
  add("e", Verdict::timeout, 50);
  add("f", Verdict::pass, 60);
  add("g", Verdict::crash, 70);
  return rs;
}

TEST(ResultJson, RunReportHasCasesAndSummary) {
  std::vector<CaseResult> rs = mixed_results();
  Summary s = summarize(rs, 1234.5);
  EXPECT_EQ(s.total, 7);
  EXPECT_EQ(s.counts[static_cast<int>(Verdict::pass)], 2);
  json j = json::parse(run_report_json(rs, s));
  ASSERT_TRUE(j["cases"].is_array());
  ASSERT_EQ(j["cases"].size(), 7u);
  for (size_t i = 0; i < rs.size(); ++i) {
    const json& c = j["cases"][i];
    EXPECT_EQ(c["name"], rs[i].name);
    EXPECT_EQ(c["file"], rs[i].file);
    EXPECT_EQ(c["verdict"], verdict_name(rs[i].verdict));
    EXPECT_EQ(c["message"], rs[i].message);
    EXPECT_TRUE(c.contains("metrics"));
    EXPECT_EQ(c["metrics"]["failing_pixels"], 15062);
    EXPECT_EQ(c["time_ms"], rs[i].time_ms);
  }
  const json& sum = j["summary"];
  EXPECT_EQ(sum["total"], 7);
  EXPECT_EQ(sum["passed"], 2);
  EXPECT_EQ(sum["failed"], 5);
  EXPECT_EQ(sum["time_ms"], 1234.5);
  EXPECT_EQ(sum["verdicts"]["fail"], 1);
  EXPECT_EQ(sum["verdicts"]["nonfinite"], 1);
  EXPECT_EQ(sum["verdicts"]["compile_error"], 1);
  EXPECT_EQ(sum["verdicts"]["timeout"], 1);
  EXPECT_EQ(sum["verdicts"]["crash"], 1);
  EXPECT_EQ(sum["verdicts"]["link_error"], 0);
  EXPECT_EQ(sum["verdicts"]["error"], 0);
}

TEST(ResultJson, BackendPerCaseAndTheRendererAskedFor) {
  std::vector<CaseResult> rs = mixed_results();
  rs[0].backend = "egl";
  json j = json::parse(run_report_json(rs, summarize(rs, 1), "egl:device 1"));
  EXPECT_EQ(j["renderer_spec"], "egl:device 1");
  EXPECT_EQ(j["cases"][0]["backend"], "egl");
  EXPECT_EQ(j["cases"][0]["renderer"], rs[0].renderer);
  EXPECT_FALSE(json::parse(run_report_json(rs, summarize(rs, 1))).contains("renderer_spec"));
}

TEST(ResultJson, AResultWrittenBeforeTheBackendFieldStillReads) {
  json j = json::parse(case_result_to_json(full_result()));
  j.erase("backend");
  CaseResult back;
  std::string err;
  ASSERT_TRUE(case_result_from_json(j.dump(), back, err)) << err;
  EXPECT_EQ(back.backend, "");
  EXPECT_EQ(back.renderer, full_result().renderer);
}

TEST(ResultJson, EmptyRunReport) {
  json j = json::parse(run_report_json({}, summarize({}, 0)));
  EXPECT_TRUE(j["cases"].is_array());
  EXPECT_EQ(j["cases"].size(), 0u);
  EXPECT_EQ(j["summary"]["total"], 0);
}

// ---------------------------------------------------------------- JUnit

// Parses `xml` with Python's minidom; returns "" when well-formed, else the error.
std::string xml_parse_error(const std::string& xml) {
  TempDir dir;
  std::string path = dir.write("report.xml", xml);
  std::string err_path = dir.str("err.txt");
  std::string cmd = "python3 -c \"import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])\" '" + path +
                    "' 2> '" + err_path + "'";
  int rc = std::system(cmd.c_str());
  return rc == 0 ? "" : "rc " + std::to_string(rc) + ": " + sc_test::read_all(err_path);
}

bool have_python() { return std::system("python3 -c 'import xml.dom.minidom' > /dev/null 2>&1") == 0; }

int attr(const std::string& xml, const std::string& element, const std::string& name) {
  std::smatch m;
  std::regex re("<" + element + "\\b[^>]*\\b" + name + "=\"([0-9]+)\"");
  if (!std::regex_search(xml, m, re)) return -1;
  return std::stoi(m[1]);
}

int count_of(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(Junit, XmlEscape) {
  EXPECT_EQ(xml_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(xml_escape("x\ny\tz\r"), "x&#10;y&#9;z&#13;");
  EXPECT_EQ(xml_escape(std::string("bell\x07 nul") + '\0' + "esc\x1b"), "bell? nul?esc?");
  EXPECT_EQ(xml_escape("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 passes through
  EXPECT_EQ(xml_escape(""), "");
}

TEST(Junit, CountsAndStructure) {
  std::vector<CaseResult> rs = mixed_results();
  JunitContext ctx{"my suite", "2026-12-16T10:00:00", "ci-runner-3"};
  std::string xml = run_report_junit(rs, summarize(rs, 2500), ctx);
  EXPECT_EQ(attr(xml, "testsuites", "tests"), 7);
  EXPECT_EQ(attr(xml, "testsuites", "failures"), 3);  // fail, nonfinite, compile_error
  EXPECT_EQ(attr(xml, "testsuites", "errors"), 2);    // timeout, crash
  EXPECT_EQ(attr(xml, "testsuite", "tests"), 7);
  EXPECT_EQ(attr(xml, "testsuite", "failures"), 3);
  EXPECT_EQ(attr(xml, "testsuite", "errors"), 2);
  EXPECT_EQ(count_of(xml, "<testcase "), 7);
  EXPECT_EQ(count_of(xml, "<failure "), 3);
  EXPECT_EQ(count_of(xml, "<error "), 2);
  EXPECT_NE(xml.find("name=\"my suite\""), std::string::npos);
  EXPECT_NE(xml.find("timestamp=\"2026-12-16T10:00:00\" hostname=\"ci-runner-3\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("time=\"2.500\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase name=\"b\" classname=\"shadercheck.cases\" file=\"cases/b.yaml\" time=\"0.020\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("type=\"nonfinite\""), std::string::npos);
  EXPECT_NE(xml.find("type=\"compile_error\""), std::string::npos);
  if (!have_python()) GTEST_SKIP() << "python3 is needed to parse the XML";
  EXPECT_EQ(xml_parse_error(xml), "") << xml;
}

TEST(Junit, EscapesEverythingUsersWrite) {
  CaseResult r = full_result();
  r.name = "a<b & \"c\" 'd'";
  r.file = "cases/<&>.yaml";
  r.message = "max error at x=1 <y> & \"z\"\x01\x02 tab\there\nline two";
  r.diagnostics.push_back(make_error("shaders/q&a.frag", 3, 1, "compile", "`<' unexpected \x1f here ]]>"));
  std::string xml = run_report_junit({r}, summarize({r}, 1), JunitContext{"suite & <co>", "", ""});
  EXPECT_EQ(xml.find("a<b"), std::string::npos);
  EXPECT_NE(xml.find("a&lt;b &amp; &quot;c&quot; &apos;d&apos;"), std::string::npos) << xml;
  EXPECT_NE(xml.find("]]&gt;"), std::string::npos) << xml;
  for (char c : xml) {
    unsigned char u = static_cast<unsigned char>(c);
    EXPECT_FALSE(u < 0x20 && u != '\n') << "raw control character " << int(u) << " in\n" << xml;
  }
  if (!have_python()) GTEST_SKIP() << "python3 is needed to parse the XML";
  EXPECT_EQ(xml_parse_error(xml), "") << xml;
}

TEST(Junit, ClassnameGroupsByFolder) {
  EXPECT_EQ(junit_classname("cases/specular/specular-highlight.yaml"), "shadercheck.cases.specular");
  EXPECT_EQ(junit_classname("./cases/../cases/basic/a.yaml"), "shadercheck.cases.basic");
  EXPECT_EQ(junit_classname("a.yaml"), "shadercheck");
  EXPECT_EQ(junit_classname("/abs/v1.2/x.yaml"), "shadercheck.abs.v1_2");
}

TEST(Junit, AttachmentsSkipsAndExpectedFailures) {
  CaseResult diff = full_result();
  diff.verdict = Verdict::fail;
  diff.written = {"out/a.png", "out/a.diff.png"};
  CaseResult skip = full_result();
  skip.name = "needs-fp64";
  skip.verdict = Verdict::unsupported;
  skip.message = "needs GL_ARB_gpu_shader_fp64";
  CaseResult xf = full_result();
  xf.name = "driver-bug";
  xf.verdict = Verdict::xfail;
  std::vector<CaseResult> rs{diff, skip, xf};
  std::string xml = run_report_junit(rs, summarize(rs, 1));
  EXPECT_NE(xml.find("[[ATTACHMENT|/"), std::string::npos) << xml;
  EXPECT_NE(xml.find("out/a.diff.png]]"), std::string::npos) << xml;
  EXPECT_EQ(attr(xml, "testsuite", "skipped"), 1);
  EXPECT_EQ(attr(xml, "testsuite", "failures"), 1);
  EXPECT_NE(xml.find("<skipped message=\"unsupported: needs GL_ARB_gpu_shader_fp64\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("expected failure"), std::string::npos) << xml;
  if (!have_python()) GTEST_SKIP() << "python3 is needed to parse the XML";
  EXPECT_EQ(xml_parse_error(xml), "") << xml;
}

TEST(Junit, EmptyRunIsWellFormed) {
  std::string xml = run_report_junit({}, summarize({}, 0));
  EXPECT_EQ(attr(xml, "testsuites", "tests"), 0);
  EXPECT_EQ(attr(xml, "testsuites", "failures"), 0);
  if (!have_python()) GTEST_SKIP() << "python3 is needed to parse the XML";
  EXPECT_EQ(xml_parse_error(xml), "") << xml;
}

TEST(Junit, ParserCatchesBrokenXml) {
  // The check itself can fail: a raw '<' in an attribute is rejected.
  if (!have_python()) GTEST_SKIP() << "python3 is needed to parse the XML";
  EXPECT_NE(xml_parse_error("<a b=\"<\"/>"), "");
  EXPECT_NE(xml_parse_error("<a>\x01</a>"), "");
}

}  // namespace

namespace {

TEST(ResultJson, InvalidUtf8InAMessageDoesNotThrow) {
  // Shader sources and case files are not always UTF-8 (a Latin-1 comment quoted
  // in a compiler message); the report must still be written.
  CaseResult r = full_result();
  r.message = "unknown key 'caf\xe9'";
  r.diagnostics[0].message = "`na\xefve' undeclared";
  std::string text;
  try {
    text = case_result_to_json(r);
  } catch (const std::exception& e) {
    FAIL() << "nlohmann::json::dump threw on invalid UTF-8: " << e.what();
  }
  CaseResult back;
  std::string err;
  EXPECT_TRUE(case_result_from_json(text, back, err)) << err;
  EXPECT_EQ(back.name, r.name);
  EXPECT_NO_THROW(run_report_json({r}, summarize({r}, 1)));
}

}  // namespace

namespace {

TEST(Junit, InvalidUtf8InAMessageStillGivesWellFormedXml) {
  if (!have_python()) GTEST_SKIP() << "python3 is needed to parse the XML";
  CaseResult r = full_result();
  r.message = "unknown key 'caf\xe9'";  // Latin-1, not UTF-8
  std::string xml = run_report_junit({r}, summarize({r}, 1));
  std::string err = xml_parse_error(xml);
  EXPECT_TRUE(err.empty()) << "the JUnit report is not well-formed: " << err;
}

}  // namespace
