// find_case_files: which files under the given folders are cases, in which order.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cases/case_loader.h"
#include "test_util.h"

using namespace sc;
using sc_test::dump;
using sc_test::TempDir;

namespace {

TEST(FindCaseFiles, RecursiveSortedAndFiltered) {
  TempDir dir;
  dir.write("suite/b.yaml", "x: 1\n");
  dir.write("suite/a.yml", "x: 1\n");
  dir.write("suite/sub/c.yaml", "x: 1\n");
  dir.write("suite/sub/deeper/d.yaml", "x: 1\n");
  dir.write("suite/sub/readme.txt", "not a case\n");
  dir.write("suite/golden.png", "");
  Diagnostics ds;
  std::vector<std::string> files = find_case_files({dir.str("suite")}, ds);
  EXPECT_TRUE(ds.empty()) << dump(ds);
  std::vector<std::string> want = {dir.str("suite/a.yml"), dir.str("suite/b.yaml"), dir.str("suite/sub/c.yaml"),
                                   dir.str("suite/sub/deeper/d.yaml")};
  EXPECT_EQ(files, want);
}

TEST(FindCaseFiles, FilesPassThroughAndOrderOfArgumentsIsKept) {
  TempDir dir;
  std::string z = dir.write("z.yaml", "x: 1\n");
  dir.write("folder/a.yaml", "x: 1\n");
  Diagnostics ds;
  std::vector<std::string> files = find_case_files({z, dir.str("folder")}, ds);
  EXPECT_TRUE(ds.empty()) << dump(ds);
  EXPECT_EQ(files, (std::vector<std::string>{z, dir.str("folder/a.yaml")}));
}

TEST(FindCaseFiles, MissingPathIsAnError) {
  TempDir dir;
  std::string good = dir.write("ok.yaml", "x: 1\n");
  std::string missing = dir.str("no/such/thing");
  Diagnostics ds;
  std::vector<std::string> files = find_case_files({missing, good}, ds);
  EXPECT_EQ(files, (std::vector<std::string>{good}));
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].severity, Severity::error);
  EXPECT_EQ(ds[0].rule, "case-missing-file");
  EXPECT_EQ(ds[0].file, missing);
}

TEST(FindCaseFiles, FolderWithoutCasesWarns) {
  TempDir dir;
  dir.write("empty/readme.txt", "");
  Diagnostics ds;
  std::vector<std::string> files = find_case_files({dir.str("empty")}, ds);
  EXPECT_TRUE(files.empty());
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].severity, Severity::warning);
  EXPECT_EQ(ds[0].rule, "no-cases");
}

TEST(FindCaseFiles, SkipsDotfilesAndOtherToolsYaml) {
  TempDir dir;
  dir.write("cases/a.yaml", "x");
  dir.write("cases/sub/b.yml", "x");
  dir.write("cases/.shadercheck-lint.yaml", "rules: {}");
  dir.write("cases/.hidden/c.yaml", "x");
  dir.write("cases/action.yml", "x");
  dir.write("cases/notes.txt", "x");
  Diagnostics ds;
  std::vector<std::string> files = find_case_files({dir.str("cases")}, ds);
  ASSERT_EQ(files.size(), 2u) << dump(ds);
  EXPECT_NE(files[0].find("cases/a.yaml"), std::string::npos);
  EXPECT_NE(files[1].find("cases/sub/b.yml"), std::string::npos);
  EXPECT_TRUE(ds.empty()) << dump(ds);
  // Named on the command line, a file is always taken.
  EXPECT_EQ(find_case_files({dir.str("cases/action.yml")}, ds).size(), 1u);
}

}  // namespace
