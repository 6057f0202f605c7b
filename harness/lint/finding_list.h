// Findings on their way from the rules and compilers to a LintResult: merged with
// the compilers' messages, freed of the messages that repeat a rule's finding,
// de-duplicated (by rule, location and symbol, never by reading message text),
// sorted, and flattened into LintResult::diagnostics with each finding's related
// notes right after it.
#pragma once
#include <string>
#include <vector>

#include "lint/lint.h"
#include "lint/rule.h"

namespace sc::lint {

// Compiler, link and tool diagnostics as findings: each message is its own symbol,
// so two different messages at one place both stay.
void append_diagnostics(FindingList& out, Diagnostics&& ds);

// Drops compiler and Mesa messages that say what a rule's finding says, with its fix:
// glslang's "deprecated" warning next to deprecated-builtin, its unlocated "Types must
// match" next to interface-mismatch, Mesa's interface link messages next to the
// interface rules, Mesa's "`x' used uninitialized" next to read-before-write.
void drop_repeats_of_rules(FindingList& fs);

// Sorts by file (in `file_order`, then by name), line and column, and removes
// duplicates: the same rule at the same place about the same symbol.
void sort_unique(FindingList& fs, const std::vector<std::string>& file_order);

// Appends `fs` to r.diagnostics (notes after their finding) and r.related_to.
void flatten_into(FindingList&& fs, LintResult& r);

}  // namespace sc::lint
