// Candidate repairs of a student's shader: the inverse of each mistake the mutator
// makes (accuracy/mutator.h), applied to the student's own text. A repair puts back a
// term, a factor, a call or a statement that is missing, takes out one too many,
// reverses a subtraction, negates reflect's light vector, puts a constant or a name
// back to the reference's, reorders the matrices, ... Where the reference shader of
// the same stage is known, it supplies the values and names (and prunes the search:
// a constant the reference also has is not suspect); without it only the edits that
// need no reference are made.
//
// Each repair is rendered by the explainer (explain.h); one whose render matches the
// expected image is reported at its line and column in the student's file.
#pragma once
#include <string>
#include <vector>

#include "explain/shader_view.h"

namespace sc {

struct Repair {
  // What the edit does to the student's code: restore-statement, restore-constant,
  // restore-layout, add-call, rename, add-term, use-local, add-factor, regroup,
  // operator, matrix-order, insert-matrix, insert-statement, reverse-subtraction,
  // negate, swap-arguments, other-uniform, other-direction, restore-call,
  // uniform-for-constant, remove-term, remove-factor, remove-call, remove-negation,
  // remove-divisor.
  std::string op;
  size_t begin = 0, end = 0;  // the student's bytes the edit replaces: the code quoted as "here"
  std::string replacement;    // what goes there
  std::string text;           // the whole shader with the edit
  // For naming the term (cause_names.h): the variable the edited statement assigns
  // (as the reference names it, when the names are paired), and the names the edit
  // puts in and takes out.
  std::string assigns;
  std::vector<std::string> added, removed;
  std::string inside;  // the call the edit sits in: "pow-exponent", "reflect", "dot", "normalize", ... or ""
  bool one_range = true;  // false: `text` changes more than [begin, end) (a name renamed everywhere)
  // Where the same edit is also made: the start of each identical copy of the statement
  // (a mistake written once and copied into every light function).
  std::vector<size_t> copies;
  bool reused = false;  // add-factor: the colour is one the student's shader already multiplies in elsewhere
  int size = 0;     // tokens taken out plus tokens put in: a student's slip is a small edit
  int closer = 0;   // change of the token distance to the reference (< 0: the edit brings it nearer)
  int names_closer = 0;  // the same over names alone (objectColor taken out, not lightColor put in its place)
};

// The order repairs are tried in: those that bring the code nearer the reference, then those
// that leave it as near, then the rest; within each the smaller edit, then the one whose
// names come nearer the reference's.
bool likelier(const Repair& x, const Repair& y);

// `#define NAME NUMBER` in a shader: the name, and the number with its byte range.
struct DefinedConstant {
  std::string name, value;
  size_t begin = 0, end = 0;
};
std::vector<DefinedConstant> defined_constants(const std::string& text);

// Every distinct repair of `student` (none equal to it or to each other), most likely
// first: those that bring the shader nearer to the reference before those that take it
// further (a compensating edit elsewhere can also make the image pass), and small
// edits before large ones; at most `limit`. `reference` may be null.
std::vector<Repair> make_repairs(const ShaderView& student, const ShaderView* reference, size_t limit);

// Two repairs applied together (their byte ranges must not overlap): the text.
bool combine_repairs(const std::string& original, const Repair& a, const Repair& b, std::string& text);

// `r` as the note quotes it: its range widened over the student's own code until the
// brackets of both the quoted code and the replacement balance ("`vec3(0.0)` here; with
// `vec3(0.1)`", not "`vec3(0.0` here"). The widened edit makes the same text.
Repair as_quoted(const std::string& original, const Repair& r);

}  // namespace sc
