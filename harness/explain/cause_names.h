// What a mutant of the reference shaders means to a student: the lighting term it
// breaks ("specular", "ambient", "light-colour", ...) and one sentence naming the
// mistake ("the specular term is left out of `ambient + diffuse + specular`").
// The term is what cause-naming is measured on (docs/GRADING.md).
#pragma once
#include <string>
#include <vector>

#include "accuracy/mutator.h"

namespace sc {

// The terms, in the order reports list them.
const std::vector<std::string>& cause_terms();

struct CauseName {
  std::string term;    // one of cause_terms()
  std::string phrase;  // for the student
};

CauseName name_cause(const Mutant& m, const std::string& shader_file);

}  // namespace sc
