#include "lint/output.h"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/github.h"
#include "core/digest.h"
#include "core/text_util.h"
#include "lint/rule_registry.h"

namespace sc::lint {

using nlohmann::json;

bool parse_format(const std::string& n, Format& out) {
  if (n == "text") out = Format::text;
  else if (n == "json") out = Format::json;
  else if (n == "sarif") out = Format::sarif;
  else if (n == "github") out = Format::github;
  else if (n == "junit") out = Format::junit;
  else return false;
  return true;
}

std::vector<RuleInfo> all_rule_infos(bool include_tool_ids) {
  std::vector<RuleInfo> out;
  for (const auto& r : make_all_rules()) out.push_back({r->id(), r->default_severity(), r->doc(), r->help()});
  if (include_tool_ids)
    for (const auto& t : tool_finding_ids()) out.push_back({t.id, t.severity, t.doc, t.doc});
  return out;
}

std::string format_report(const LintResult& r, Format f, const ReportOptions& o) {
  std::map<std::string, std::string> sources;
  switch (f) {
    case Format::text: return format_text(r, sources, o.color) + format_summary(r) + "\n";
    case Format::json: return format_json(r);
    case Format::sarif: return format_sarif(r, o);
    case Format::github: return format_github(r, o);
    case Format::junit: return format_junit(r, o);
  }
  return "";
}

std::string format_text(const LintResult& r, std::map<std::string, std::string>& sources, bool color) {
  std::string out;
  for (const auto& d : r.diagnostics) {
    out += format(d, color) + "\n";
    if (d.file.empty() || d.line <= 0) continue;
    auto it = sources.find(d.file);
    if (it == sources.end()) {
      std::string text;
      read_text_file(d.file, text);
      it = sources.emplace(d.file, text).first;
    }
    out += caret_excerpt(d, it->second, color);
  }
  return out;
}

std::string format_summary(const LintResult& r) {
  int n[3] = {0, 0, 0};
  for (size_t i = 0; i < r.diagnostics.size(); ++i)
    if (!r.is_related(i)) ++n[static_cast<int>(r.diagnostics[i].severity)];  // a related note is part of its finding
  auto count = [](int k, const char* word) {
    return std::to_string(k) + " " + word + (k == 1 ? "" : "s");
  };
  std::string s = "shadercheck lint: " + count(n[2], "error") + ", " + count(n[1], "warning") + ", " +
                  count(n[0], "note") + " in " + count(r.files, "file");
  if (r.suppressed) s += "; " + std::to_string(r.suppressed) + " suppressed by NOLINT";
  return s;
}

std::string format_json(const LintResult& r) {
  json ds = json::array();
  int n[3] = {0, 0, 0};
  for (size_t i = 0; i < r.diagnostics.size(); ++i) {
    const Diagnostic& d = r.diagnostics[i];
    json entry = {{"file", d.file}, {"line", d.line}, {"column", d.column}, {"severity", severity_name(d.severity)},
                  {"rule", d.rule}, {"message", d.message}};
    if (r.is_related(i)) {
      // A related location belongs to its finding: {"notes": [{file, line, column, message}]}.
      if (!ds.empty()) ds.back()["notes"].push_back(entry);
      continue;
    }
    ++n[static_cast<int>(d.severity)];
    ds.push_back(entry);
  }
  json doc = {{"version", 1},
              {"files", r.paths},
              {"diagnostics", ds},
              {"summary", {{"errors", n[2]}, {"warnings", n[1]}, {"notes", n[0]}, {"suppressed", r.suppressed},
                           {"files", r.files}}}};
  return doc.dump(2) + "\n";
}

namespace {

std::string uri_encode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') out += static_cast<char>(c);
    else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

const char* sarif_level(Severity s) {
  switch (s) {
    case Severity::note: return "note";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "error";
}

}  // namespace

std::string format_sarif(const LintResult& r, const ReportOptions& o) {
  std::string root = o.root.empty() ? github_root() : o.root;
  char buf[PATH_MAX];
  std::string abs_root = ::realpath(root.c_str(), buf) ? std::string(buf) : root;
  if (abs_root.empty() || abs_root.back() != '/') abs_root += '/';
  std::vector<RuleInfo> infos = all_rule_infos(true);
  json rules = json::array();
  std::map<std::string, int> index;
  for (const auto& i : infos) {
    index[i.id] = static_cast<int>(rules.size());
    rules.push_back({{"id", i.id},
                     {"name", i.id},
                     {"shortDescription", {{"text", i.doc}}},
                     {"fullDescription", {{"text", i.help}}},
                     {"help", {{"text", i.help}, {"markdown", "**" + i.id + "**: " + i.help}}},
                     {"defaultConfiguration", {{"level", sarif_level(i.severity)}}}});
  }
  json results = json::array();
  json notifications = json::array();
  // Every location has a region (code scanning places none without one): a
  // diagnostic with no line of its own points at line 1 (its message says so).
  auto location = [&](const Diagnostic& d) {
    std::string rel = path_relative_to(d.file, abs_root);
    json artifact;
    if (!rel.empty() && rel[0] == '/') artifact = {{"uri", "file://" + uri_encode(rel)}};
    else artifact = {{"uri", uri_encode(rel)}, {"uriBaseId", "%SRCROOT%"}};
    json region = {{"startLine", d.line > 0 ? d.line : 1}};
    if (d.line > 0 && d.column > 0) region["startColumn"] = d.column;
    return json{{"physicalLocation", {{"artifactLocation", artifact}, {"region", region}}}};
  };
  // A fingerprint that survives lines moving: the rule, the file, the text of the
  // line (whitespace trimmed) and which occurrence of that key it is.
  std::map<std::string, std::string> sources;
  std::map<std::string, int> occurrences;
  auto fingerprint = [&](const Diagnostic& d, const std::string& rule) {
    std::string line_text;
    if (d.line > 0) {
      auto src = sources.find(d.file);
      if (src == sources.end()) {
        std::string text;
        read_text_file(d.file, text);
        src = sources.emplace(d.file, std::move(text)).first;
      }
      size_t at = 0;
      for (int l = 1; l < d.line && at != std::string::npos; ++l) {
        at = src->second.find('\n', at);
        if (at != std::string::npos) ++at;
      }
      if (at != std::string::npos) line_text = trim(src->second.substr(at, src->second.find('\n', at) - at));
    }
    std::string key = rule + '\0' + path_relative_to(d.file, abs_root) + '\0' + line_text;
    key += '\0' + std::to_string(occurrences[key]++);
    return digest_of(key.data(), key.size()).hex();
  };
  std::vector<int> result_of(r.diagnostics.size(), -1);  // diagnostic index -> index in results
  for (size_t i = 0; i < r.diagnostics.size(); ++i) {
    const Diagnostic& d = r.diagnostics[i];
    if (r.is_related(i)) {
      // A related note ("declared here") is a relatedLocation of its finding's result.
      int parent_index = static_cast<size_t>(r.related_to[i]) < result_of.size() ? result_of[r.related_to[i]] : -1;
      if (parent_index >= 0 && !d.file.empty()) {
        json& parent = results[static_cast<size_t>(parent_index)];
        json loc = location(d);
        loc["id"] = parent.contains("relatedLocations") ? parent["relatedLocations"].size() : size_t{0};
        loc["message"] = {{"text", d.message}};
        parent["relatedLocations"].push_back(loc);
      }
      continue;
    }
    if (d.file.empty()) {
      // Code scanning wants a location on every result; tool-level problems (no file)
      // are reported as notifications of the invocation instead.
      notifications.push_back({{"level", sarif_level(d.severity)},
                               {"message", {{"text", d.message}}},
                               {"descriptor", {{"id", d.rule.empty() ? "shadercheck" : d.rule}}}});
      continue;
    }
    json res = {{"ruleId", d.rule.empty() ? "compile" : d.rule},
                {"level", sarif_level(d.severity)},
                {"message", {{"text", d.message}}}};
    auto it = index.find(res["ruleId"].get<std::string>());
    if (it != index.end()) res["ruleIndex"] = it->second;
    if (d.line <= 0) res["message"]["text"] = d.message + " (reported at line 1: the finding has no line of its own)";
    res["locations"] = json::array({location(d)});
    res["partialFingerprints"] = {{"shadercheck/v1", fingerprint(d, res["ruleId"].get<std::string>())}};
    result_of[i] = static_cast<int>(results.size());
    results.push_back(res);
  }
  json run = {{"tool",
               {{"driver",
                 {{"name", "shadercheck"},
                  {"version", o.tool_version},
                  {"informationUri", "https://github.com/shadercheck/shadercheck"},
                  {"rules", rules}}}}},
              {"invocations",
               json::array({{{"executionSuccessful", !r.setup_error},
                             {"toolExecutionNotifications", notifications}}})},
              {"originalUriBaseIds", {{"%SRCROOT%", {{"uri", "file://" + uri_encode(abs_root)}}}}},
              {"results", results}};
  json doc = {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"}, {"version", "2.1.0"},
              {"runs", json::array({run})}};
  return doc.dump(2) + "\n";
}

std::string format_github(const LintResult& r, const ReportOptions& o) {
  std::string root = o.root.empty() ? github_root() : o.root;
  std::string out;
  for (const auto& d : r.diagnostics) {
    const char* cmd = d.severity == Severity::error ? "error" : d.severity == Severity::warning ? "warning" : "notice";
    out += "::";
    out += cmd;
    std::vector<std::string> props;
    if (!d.file.empty()) props.push_back("file=" + github_escape_property(path_relative_to(d.file, root)));
    if (d.line > 0) props.push_back("line=" + std::to_string(d.line));
    if (d.line > 0 && d.column > 0) props.push_back("col=" + std::to_string(d.column));
    if (!d.rule.empty()) props.push_back("title=" + github_escape_property("shadercheck " + d.rule));
    for (size_t i = 0; i < props.size(); ++i) out += (i ? "," : " ") + props[i];
    out += "::" + github_escape_data(d.message) + "\n";
  }
  return out;
}

std::string format_junit(const LintResult& r, const ReportOptions& o) {
  // One testcase per file; a diagnostic belongs to the file it points at, and a
  // finding in an included file to that file's own testcase.
  std::vector<std::string> files = r.paths;
  for (const auto& d : r.diagnostics)
    if (!d.file.empty() && std::find(files.begin(), files.end(), d.file) == files.end()) files.push_back(d.file);
  bool tool_level = false;
  for (const auto& d : r.diagnostics) tool_level = tool_level || d.file.empty();
  if (tool_level) files.push_back("");
  int failures = 0;
  std::ostringstream cases;
  for (const auto& f : files) {
    std::vector<const Diagnostic*> fail, other;
    for (const auto& d : r.diagnostics) {
      if (d.file != f) continue;
      (static_cast<int>(d.severity) >= static_cast<int>(o.fail_on) ? fail : other).push_back(&d);
    }
    cases << "    <testcase name=\"" << xml_escape(f.empty() ? "(shadercheck)" : f)
          << "\" classname=\"shadercheck.lint\" time=\"0\">\n";
    if (!fail.empty()) {
      ++failures;
      std::string body;
      for (auto* d : fail) body += format(*d) + "\n";
      cases << "      <failure message=\"" << xml_escape(format(*fail[0])) << "\" type=\"" << xml_escape(fail[0]->rule)
            << "\">" << xml_escape(body) << "</failure>\n";
    }
    if (!other.empty()) {
      std::string body;
      for (auto* d : other) body += format(*d) + "\n";
      cases << "      <system-out>" << xml_escape(body) << "</system-out>\n";
    }
    cases << "    </testcase>\n";
  }
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<testsuites name=\"shadercheck lint\" tests=\"" << files.size() << "\" failures=\"" << failures
     << "\" errors=\"0\" time=\"0\">\n"
     << "  <testsuite name=\"shadercheck lint\" tests=\"" << files.size() << "\" failures=\"" << failures
     << "\" errors=\"0\" skipped=\"0\" time=\"0\">\n"
     << cases.str() << "  </testsuite>\n</testsuites>\n";
  return os.str();
}

bool format_rule_list(const std::string& format, std::string& out) {
  std::vector<RuleInfo> infos = all_rule_infos(false);
  if (format == "text") {
    size_t w = 0;
    for (const auto& i : infos) w = std::max(w, i.id.size());
    for (const auto& i : infos) {
      std::string sev = severity_name(i.severity);
      out += i.id + std::string(w + 2 - i.id.size(), ' ') + sev + std::string(9 - sev.size(), ' ') + i.doc + "\n";
    }
    return true;
  }
  if (format == "markdown") {
    out += "| Rule | Default | What it finds |\n|---|---|---|\n";
    for (const auto& i : infos) {
      std::string doc = i.doc;
      std::string esc;
      for (char c : doc) esc += c == '|' ? std::string("\\|") : std::string(1, c);
      out += "| `" + i.id + "` | " + severity_name(i.severity) + " | " + esc + " |\n";
    }
    return true;
  }
  if (format == "json") {
    json a = json::array();
    for (const auto& i : infos)
      a.push_back({{"id", i.id}, {"severity", severity_name(i.severity)}, {"doc", i.doc}, {"help", i.help}});
    out = a.dump(2) + "\n";
    return true;
  }
  return false;
}

}  // namespace sc::lint
