// A student's shader as the explainer reads it: its statements (who assigns what,
// from which tokens), its declarations (uniforms with struct members expanded,
// inputs, outputs, locals) and where each byte sits (line, column). Quoting is
// always the source text between two byte offsets, never tokens joined again.
//
// `align` pairs the student's names and statements with the reference shader's of
// the same stage, so a repair can bring back the reference's code in the student's
// own names (their `N` for the reference's `norm`) and a note can quote the
// student's line that corresponds to the reference's.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "accuracy/mutator_tokens.h"

namespace sc {

struct Statement {
  size_t first = 0, last = 0;  // token indices; `last` is the ';'
  std::string type;            // declared type ("vec3", "float") or "" for an assignment to an existing name
  std::string lhs;             // the assigned variable ("ambient", "FragColor", "gl_Position"); "" for none
  std::string op;              // "=", "+=", "*=", ...; "" when nothing is assigned
  size_t rhs_first = 1, rhs_last = 0;  // tokens of the right-hand side; empty when rhs_first > rhs_last
  bool has_rhs() const { return rhs_first <= rhs_last; }
};

class ShaderView {
 public:
  explicit ShaderView(std::string text);

  const std::string& text() const { return text_; }
  const std::vector<Token>& tokens() const { return t_; }
  const std::vector<Statement>& statements() const { return statements_; }

  // Source text of tokens [first, last], as written (spacing and comments inside kept).
  std::string source(size_t first, size_t last) const;
  int line_of(size_t offset) const;
  int column_of(size_t offset) const;  // 1-based, in bytes

  bool is(size_t i, const char* s) const { return i < t_.size() && t_[i].text == s; }
  size_t close_of(size_t open) const;  // the token closing the bracket at `open`, or tokens().size()
  size_t open_of(size_t close) const;  // the token opening the bracket closed at `close`, or tokens().size()

  // Declarations: uniforms by the name code uses ("lightColor", "light.diffuse"), with their type.
  const std::map<std::string, std::string>& uniforms() const { return uniforms_; }
  const std::map<std::string, std::string>& locals() const { return locals_; }  // function locals
  const std::map<std::string, std::string>& inputs() const { return inputs_; }
  const std::map<std::string, std::string>& outputs() const { return outputs_; }
  // The token that declares a name (uniform, input, output, local), or tokens().size().
  size_t declaration_of(const std::string& name) const;
  // Names (uniforms and members "light.diffuse" included) read anywhere outside their declaration.
  const std::set<std::string>& used() const { return used_; }
  bool declared(const std::string& name) const;
  // Every identifier (and member path "a.b") read in tokens [first, last].
  std::set<std::string> names_in(size_t first, size_t last) const;

  // The uniform or member path starting at token i ("light.diffuse" takes three tokens): its last token.
  bool name_at(size_t i, std::string& name, size_t& last) const;

 private:
  void collect();

  std::string text_;
  std::vector<Token> t_;
  std::vector<size_t> line_starts_;
  std::vector<Statement> statements_;
  std::map<std::string, std::string> uniforms_, locals_, inputs_, outputs_;
  std::map<std::string, size_t> declarations_;
  std::set<std::string> used_;
};

// The student's names and statements paired with the reference's (same stage).
struct Alignment {
  std::map<std::string, std::string> to_reference;  // student's local name -> reference's
  std::map<std::string, std::string> to_student;    // the inverse
  // For each reference statement, the index of the student's statement that does its
  // job (same assigned variable, or the most alike), or -1.
  std::vector<int> student_statement;
};

Alignment align(const ShaderView& student, const ShaderView& reference);

// The reference text `tokens [first, last]` of `ref` with its local names written as the
// student's; false when it reads a name the student's shader does not declare (it would
// not compile there).
bool in_student_names(const ShaderView& ref, size_t first, size_t last, const Alignment& a,
                      const ShaderView& student, std::string& out);

// The same, where a local of the reference's that the student does not have (a one-line
// output has no `result`) is written out as its one definition, in brackets unless it is
// the whole text; `names` gets the reference's names the text reads, the definitions' included.
bool in_student_names_inlined(const ShaderView& ref, size_t first, size_t last, const Alignment& a,
                              const ShaderView& student, std::string& out, std::set<std::string>& names,
                              int depth = 2);

}  // namespace sc
