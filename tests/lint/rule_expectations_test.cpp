// Every rule's test shaders, with the findings they must produce written inline
// (in a case file after '#'), clang-tidy CHECK-MESSAGES style:
//   code;  // EXPECT: rule-id[, rule-id...]          a finding of the rule on this line
//   code;  // EXPECT: warning@:18 float-equality "floating-point comparison with '=='"
//   code;  // EXPECT: note@3:10 interface-mismatch "declared here", error@:9 interface-mismatch
// An item is [severity][@[line]:column] rule-id ["message substring"]: the line is this
// one when left out, absolute (12) or relative (+1, -2); what an item gives must match.
// tests/lint/shaders/<rule-id>/ holds a firing input (fires.*) and a silent one
// (silent*); a folder is linted the way the CLI lints it (same-stem pairs), case
// files in it with --cases, and then the shaders no case names as files without cases
// (so a silent_without_cases.frag beside case files is linted too). The findings
// (related notes included) must match the expectations exactly: no missing and no
// extra one from any rule, so each file is clean for all the others.
#include <dirent.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/text_util.h"
#include "lint/lint.h"
#include "lint/rule_registry.h"
#include "lint/stage.h"

namespace {

const std::string kShaders = LINT_TEST_SHADERS;
constexpr long kFiringCasesPerRule = 20;

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d))
      if (e->d_name[0] != '.') out.push_back(e->d_name);
    ::closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string base_name(const std::string& p) { return p.substr(p.rfind('/') + 1); }

bool ends_with(const std::string& s, const std::string& x) {
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

struct Expectation {
  std::string key;       // "file:line rule", what every finding is matched on
  std::string severity;  // "" = any
  int column = 0;        // 0 = any
  std::string message;   // a substring; "" = any
  std::string text;      // as written, for failure messages
};

// Splits an EXPECT list at commas outside quotes.
std::vector<std::string> split_items(const std::string& list) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : list) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

// Parses one item; false (with `error`) when it is malformed.
bool parse_item(const std::string& file, int line, std::string item, Expectation& e, std::string& error) {
  e.text = item;
  std::smatch m;
  static const std::regex form(R"(^(note|warning|error)?(@([+-]?[0-9]*):([0-9]+))?\s*([a-z0-9-]+)\s*(\"([^"]*)\")?$)");
  if (!std::regex_match(item, m, form)) {
    error = file + ":" + std::to_string(line) + ": malformed EXPECT item '" + item + "'";
    return false;
  }
  e.severity = m[1];
  int at = line;
  std::string l = m[3];
  if (!l.empty()) at = (l[0] == '+' || l[0] == '-') ? line + std::stoi(l) : std::stoi(l);
  if (m[4].matched) e.column = std::stoi(m[4]);
  e.message = m[7];
  e.key = file + ":" + std::to_string(at) + " " + std::string(m[5]);
  return true;
}

std::vector<Expectation> expectations(const std::string& dir, std::vector<std::string>& errors) {
  std::vector<Expectation> out;
  for (const auto& f : list_dir(dir)) {
    std::string text;
    sc::read_text_file(dir + "/" + f, text);
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      size_t p = line.find("EXPECT:");
      if (p == std::string::npos) continue;
      // The list ends with its comment (a block comment's "*/").
      std::string list = line.substr(p + 7);
      size_t close = list.find("*/");
      if (close != std::string::npos) list.resize(close);
      for (std::string item : split_items(list)) {
        item = sc::trim(item);
        if (item.empty()) continue;
        Expectation e;
        std::string error;
        if (parse_item(f, n, item, e, error)) out.push_back(e);
        else errors.push_back(error);
      }
    }
  }
  return out;
}

bool satisfies(const sc::Diagnostic& d, const Expectation& e) {
  return (e.severity.empty() || e.severity == sc::severity_name(d.severity)) && (e.column == 0 || e.column == d.column) &&
         (e.message.empty() || d.message.find(e.message) != std::string::npos);
}

sc::lint::LintResult lint_dir(const std::string& dir) {
  sc::lint::LintOptions opt;
  opt.find_config = false;
  sc::lint::Linter linter(opt);
  std::vector<std::string> cases;
  for (const auto& f : list_dir(dir))
    if (ends_with(f, ".yaml")) cases.push_back(dir + "/" + f);
  if (cases.empty()) return linter.lint_paths({dir});
  sc::lint::LintResult r = linter.lint_cases(cases);
  // The cases lint only the pairs they name: lint the other shaders as the CLI lints files
  // without --cases, or a file here would look tested and never be linted.
  std::set<std::filesystem::path> linted;
  for (const std::string& p : r.paths) linted.insert(std::filesystem::weakly_canonical(p));
  std::vector<std::string> rest;
  sc::lint::Stage stage;
  for (const auto& f : list_dir(dir))
    if (sc::lint::stage_from_path(f, stage) && !linted.count(std::filesystem::weakly_canonical(dir + "/" + f)))
      rest.push_back(dir + "/" + f);
  if (!rest.empty()) r.merge(linter.lint_paths(rest));
  return r;
}

class RuleExpectations : public ::testing::TestWithParam<std::string> {};

TEST_P(RuleExpectations, FindingsMatchInlineExpectations) {
  const std::string id = GetParam();
  const std::string dir = kShaders + "/" + id;
  std::vector<std::string> files = list_dir(dir);
  ASSERT_FALSE(files.empty()) << "rule " << id << " has no test folder " << dir;
  bool has_silent = std::any_of(files.begin(), files.end(), [](const std::string& f) { return f.rfind("silent", 0) == 0; });
  EXPECT_TRUE(has_silent) << dir << " needs a silent* input on which " << id << " stays quiet";

  std::vector<std::string> errors;
  std::vector<Expectation> expected = expectations(dir, errors);
  for (const std::string& e : errors) ADD_FAILURE() << e;
  // Depth, clang-tidy's CHECK-MESSAGES style: dozens of findings of the rule, each pinned to its
  // severity, column and message, not one or two.
  const long detailed = std::count_if(expected.begin(), expected.end(), [&](const Expectation& e) {
    return ends_with(e.key, " " + id) && !e.severity.empty() && e.column > 0 && !e.message.empty();
  });
  EXPECT_GE(detailed, kFiringCasesPerRule)
      << dir << " has " << detailed << " '// EXPECT: severity@:column " << id
      << " \"message\"' items; every rule needs at least " << kFiringCasesPerRule;

  sc::lint::LintResult r = lint_dir(dir);
  EXPECT_FALSE(r.setup_error);
  std::string report;
  std::vector<std::string> actual_keys;
  for (const auto& d : r.diagnostics) {
    actual_keys.push_back(base_name(d.file) + ":" + std::to_string(d.line) + " " + d.rule);
    report += sc::format(d) + "\n";
  }
  // Match the most specific expectations first, so a plain one cannot take the finding a
  // detailed one needs.
  std::vector<const Expectation*> order;
  for (const auto& e : expected) order.push_back(&e);
  std::stable_sort(order.begin(), order.end(), [](const Expectation* a, const Expectation* b) {
    auto details = [](const Expectation* e) { return !e->severity.empty() + (e->column > 0) + !e->message.empty(); };
    return details(a) > details(b);
  });
  std::vector<bool> used(r.diagnostics.size(), false);
  std::string missing, extra;
  for (const Expectation* e : order) {
    bool found = false, near = false;
    for (size_t i = 0; i < r.diagnostics.size() && !found; ++i) {
      if (used[i] || actual_keys[i] != e->key) continue;
      near = true;
      if (satisfies(r.diagnostics[i], *e)) used[i] = found = true;
    }
    if (!found) missing += "  " + e->key + " (" + e->text + ")" + (near ? ": column, severity or message differ" : "") + "\n";
  }
  for (size_t i = 0; i < r.diagnostics.size(); ++i)
    if (!used[i]) extra += "  " + actual_keys[i] + "\n";
  EXPECT_TRUE(missing.empty() && extra.empty()) << "missing:\n" << missing << "unexpected:\n" << extra
                                                << "all findings:\n" << report;
  // Every finding of the rule under test has a column and a message.
  for (const auto& d : r.diagnostics)
    if (d.rule == id) {
      EXPECT_FALSE(d.message.empty());
      EXPECT_GT(d.line, 0) << sc::format(d);
    }
}

std::vector<std::string> rule_ids() {
  std::vector<std::string> ids;
  for (const auto& r : sc::lint::make_all_rules()) ids.push_back(r->id());
  return ids;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllRules, RuleExpectations, ::testing::ValuesIn(rule_ids()), test_name);

TEST(RuleRegistry, IdsAreUniqueKebabCaseWithDocs) {
  std::set<std::string> seen;
  for (const auto& r : sc::lint::make_all_rules()) {
    std::string id = r->id();
    EXPECT_TRUE(seen.insert(id).second) << "duplicate rule id " << id;
    for (char c : id) EXPECT_TRUE((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-') << id;
    EXPECT_FALSE(std::string(r->doc()).empty()) << id;
    EXPECT_EQ(std::string(r->doc()).find('\n'), std::string::npos) << id << ": doc must be one line";
  }
}

TEST(RuleRegistry, EveryTestFolderNamesARule) {
  std::vector<std::string> ids = rule_ids();
  for (const auto& d : list_dir(kShaders)) {
    if (d.rfind("rule-", 0) == 0 || d == "misc") continue;
    EXPECT_NE(std::find(ids.begin(), ids.end(), d), ids.end()) << "tests/lint/shaders/" << d << " names no rule";
  }
}

}  // namespace
