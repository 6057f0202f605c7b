// Every rule's test shaders, with the findings they must produce written inline:
//   code;  // EXPECT: rule-id[, rule-id...]     (in a case file: # EXPECT: ...)
// tests/lint/shaders/<rule-id>/ holds a firing input (fires.*) and a silent one
// (silent*); a folder is linted the way the CLI lints it (same-stem pairs), case
// files in it with --cases. The findings must match the expectations exactly: no
// missing and no extra finding from any rule, so each file is clean for all the others.
#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/text_util.h"
#include "lint/lint.h"
#include "lint/rule_registry.h"

namespace {

const std::string kShaders = LINT_TEST_SHADERS;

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

// "file:line rule" for each expectation / finding, so a failure shows a readable diff.
std::multiset<std::string> expectations(const std::string& dir) {
  std::multiset<std::string> out;
  for (const auto& f : list_dir(dir)) {
    std::string text;
    sc::read_text_file(dir + "/" + f, text);
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      size_t p = line.find("EXPECT:");
      if (p == std::string::npos) continue;
      std::string list = line.substr(p + 7);
      std::stringstream items(list);
      std::string item;
      while (std::getline(items, item, ',')) {
        item = sc::trim(item);
        if (!item.empty()) out.insert(f + ":" + std::to_string(n) + " " + item);
      }
    }
  }
  return out;
}

sc::lint::LintResult lint_dir(const std::string& dir) {
  sc::lint::LintOptions opt;
  opt.find_config = false;
  sc::lint::Linter linter(opt);
  std::vector<std::string> cases;
  for (const auto& f : list_dir(dir))
    if (ends_with(f, ".yaml")) cases.push_back(dir + "/" + f);
  return cases.empty() ? linter.lint_paths({dir}) : linter.lint_cases(cases);
}

class RuleExpectations : public ::testing::TestWithParam<std::string> {};

TEST_P(RuleExpectations, FindingsMatchInlineExpectations) {
  const std::string id = GetParam();
  const std::string dir = kShaders + "/" + id;
  std::vector<std::string> files = list_dir(dir);
  ASSERT_FALSE(files.empty()) << "rule " << id << " has no test folder " << dir;
  bool has_silent = std::any_of(files.begin(), files.end(), [](const std::string& f) { return f.rfind("silent", 0) == 0; });
  EXPECT_TRUE(has_silent) << dir << " needs a silent* input on which " << id << " stays quiet";

  std::multiset<std::string> expected = expectations(dir);
  bool fires = std::any_of(expected.begin(), expected.end(),
                           [&](const std::string& e) { return ends_with(e, " " + id); });
  EXPECT_TRUE(fires) << dir << " has no '// EXPECT: " << id << "' line";

  sc::lint::LintResult r = lint_dir(dir);
  EXPECT_FALSE(r.setup_error);
  std::multiset<std::string> actual;
  std::string report;
  for (const auto& d : r.diagnostics) {
    actual.insert(base_name(d.file) + ":" + std::to_string(d.line) + " " + d.rule);
    report += sc::format(d) + "\n";
  }
  std::vector<std::string> missing, extra;
  std::set_difference(expected.begin(), expected.end(), actual.begin(), actual.end(), std::back_inserter(missing));
  std::set_difference(actual.begin(), actual.end(), expected.begin(), expected.end(), std::back_inserter(extra));
  std::string m, x;
  for (auto& s : missing) m += "  " + s + "\n";
  for (auto& s : extra) x += "  " + s + "\n";
  EXPECT_TRUE(missing.empty() && extra.empty()) << "missing:\n" << m << "unexpected:\n" << x << "all findings:\n" << report;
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
