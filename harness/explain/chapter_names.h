// The names of the mistakes of the chapters after Materials (texture maps and their
// coordinates, attenuation, the spotlight's cone, several lights), for a mutant of the
// reference and for an edit of the student's file. cause_names.h asks these first.
#pragma once
#include <string>

#include "accuracy/mutator.h"
#include "explain/cause_names.h"
#include "explain/repairs.h"

namespace sc {

// The operators of the chapters after Materials (mutator_operators.h), and the old ones
// where they touch those chapters' names: fills `c`; false when `m` is none of them.
// `lhs` is the variable the mutated statement assigns, `where` the phrase's place.
bool name_chapter_cause(const Mutant& m, const std::string& lhs, const std::string& where, CauseName& c);

// The chapters' term of an edit of the student's file; "" when it is none of theirs.
std::string chapter_repair_term(const Repair& r);

}  // namespace sc
