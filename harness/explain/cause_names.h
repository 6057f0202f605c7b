// What a mistake means to a student: the lighting term it breaks ("specular",
// "ambient", "light-colour", ...) and one sentence naming it. For a mutant of the
// reference ("the specular term is left out of `ambient + diffuse + specular`") and
// for a repair of the student's own file (the term of what the edit touches). The
// term is what cause-naming is measured on (docs/GRADING.md). Quoted code is always
// source text cut by byte offsets, never tokens joined again.
#pragma once
#include <string>
#include <vector>

#include "accuracy/mutator.h"
#include "explain/repairs.h"

namespace sc {

// The terms, in the order reports list them.
const std::vector<std::string>& cause_terms();

struct CauseName {
  std::string term;    // one of cause_terms()
  std::string phrase;  // for the student
};

// `quote_line`: say which line (m.context, the statement the edit is in) it is in.
CauseName name_cause(const Mutant& m, bool quote_line = true);

// The term of a repair of the student's shader (the mistake it undoes); `vertex`: the
// stage it edits.
std::string repair_term(const Repair& r, bool vertex);
// The same, with a second term where one edit puts back the names of two (the first is
// repair_term's unless the edit restores two terms' names equally: then theirs, in order).
std::vector<std::string> repair_terms(const Repair& r, bool vertex);

// The part of `before` that `after` lacks, as `before`'s own text (token-wise: for
// "specularStrength * spec" -> "spec" it is "specularStrength", never "ularStrength");
// "" when nothing is removed.
std::string removed_part(const std::string& before, const std::string& after);

// `text` in backquotes, on one line.
std::string code_quote(const std::string& text);

// "`0.8` here; with `0.1`": what a repair of `original` changes, `place` being "here" or
// "at 31:19" (and the lines of the statement's copies the same edit is made in).
std::string edit_phrase(const std::string& original, const Repair& r, const std::string& place);

}  // namespace sc
