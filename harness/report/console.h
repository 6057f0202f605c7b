// The console report: a line per case as it finishes ("PASS: name (3 of 12)"),
// then the problems grouped at the end and aligned totals, like LLVM lit.
#pragma once
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "run/case_result.h"

namespace sc {

struct ConsoleStyle {
  bool color = false;        // a terminal (core/terminal.h): verdict labels and diagnostics in colour
  bool diagnostics = true;   // false: the case lines only (--format github prints them as annotations)
};

// `seen`, when given, holds warnings and notes already printed in this run: the
// same lint finding on a pair shared by many cases is printed once.
void print_case_line(std::ostream& os, const CaseResult& r, int index, int total,
                     std::set<std::string>* seen = nullptr, const ConsoleStyle& style = {});
void print_summary(std::ostream& os, const std::vector<CaseResult>& results, const Summary& s,
                   const ConsoleStyle& style = {});

}  // namespace sc
