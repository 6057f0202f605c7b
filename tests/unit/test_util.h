// Small helpers shared by the unit tests: temporary folders and files.
#pragma once
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include "core/diagnostic.h"

namespace sc_test {

namespace fs = std::filesystem;

// A fresh folder under $TMPDIR, removed with everything in it when the object goes.
class TempDir {
 public:
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "sc_unit_XXXXXX").string();
    if (!::mkdtemp(templ.data())) std::abort();
    path_ = templ;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string str(const std::string& rel = "") const { return rel.empty() ? path_.string() : (path_ / rel).string(); }

  // Writes `text` to `rel` (creating folders) and returns the full path.
  std::string write(const std::string& rel, const std::string& text) const {
    fs::path p = path_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out << text;
    return p.string();
  }

 private:
  fs::path path_;
};

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every diagnostic, one per line, for failure messages.
inline std::string dump(const sc::Diagnostics& ds) {
  std::string s;
  for (const auto& d : ds) s += "  " + sc::format(d) + "\n";
  return s.empty() ? "  (no diagnostics)\n" : s;
}

inline int count_severity(const sc::Diagnostics& ds, sc::Severity s) {
  int n = 0;
  for (const auto& d : ds) n += d.severity == s;
  return n;
}

}  // namespace sc_test
