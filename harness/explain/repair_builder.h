// The machinery the repair operators share (repairs.cpp: the ones that bring back the
// reference's code; repairs_local.cpp: the ones that need only the student's code).
// Private to explain/.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "explain/repairs.h"
#include "explain/shader_view.h"

namespace sc::repair {

class Builder {
 public:
  Builder(const ShaderView& s, const ShaderView* r, size_t limit);

  const ShaderView& s;   // the student's shader
  const ShaderView* r;   // the reference's, or null
  Alignment a;           // empty without a reference

  bool full() const { return out_.size() >= limit_; }
  std::vector<Repair> take() { return std::move(out_); }

  // Replace the student's bytes [begin, end) by `replacement`; false when it is not kept
  // (full, no change, or the same text as an earlier repair). `last()` is the one kept.
  bool emit(const std::string& op, size_t begin, size_t end, const std::string& replacement,
            std::vector<std::string> added = {}, std::vector<std::string> removed = {});
  bool emit_tokens(const std::string& op, size_t first, size_t last, const std::string& replacement,
                   std::vector<std::string> added = {}, std::vector<std::string> removed = {}) {
    return emit(op, s.tokens()[first].begin, s.tokens()[last].end, replacement, std::move(added), std::move(removed));
  }
  // A repair whose text was built whole (a rename in several places); [begin, end) is the place shown.
  bool emit_text(const std::string& op, size_t begin, size_t end, const std::string& replacement, std::string text,
                 std::vector<std::string> added, std::vector<std::string> removed, bool one_range = false);
  Repair& last() { return out_.back(); }

  // The student's statement holding token i, or -1.
  int statement_at(size_t i) const;
  // The reference's statement the student's statement k does the job of, or null.
  const Statement* reference_statement(int k) const;
  // The variable statement k assigns, as the reference names it.
  std::string assigns(int k) const;
  // The name a global declaration holding token k declares (`const float SHININESS = 256.0;`), or "".
  std::string global_declared(size_t k) const;
  // The name of the function whose body holds token k (`reflectOwn`), or "".
  std::string function_at(size_t k) const;
  // Whether `name` is pow()'s exponent somewhere in the shader.
  bool used_as_exponent(const std::string& name) const;
  std::string reference_name(const std::string& student_name) const;
  // A primary (name, member path, call, literal, bracket group) ending or starting at token k.
  bool primary_ending(size_t k, size_t& first) const;
  bool primary_starting(size_t k, size_t& last) const;
  // The depth-0 `sep`-separated parts of tokens [first, last].
  std::vector<std::pair<size_t, size_t>> split(size_t first, size_t last, const char* sep) const;
  // The colour uniforms: vec3 uniforms (and members) that are not positions.
  std::vector<std::string> colour_uniforms() const;
  // Locals declared (and so usable) before token i, of the given type.
  std::vector<std::string> locals_before(size_t i, const std::string& type) const;
  bool is_vec3(const std::string& name) const;

  // The student's `#define NAME NUMBER` constants.
  const std::vector<DefinedConstant>& defines() const { return defines_; }

 private:
  size_t limit_;
  std::vector<DefinedConstant> defines_;
  mutable bool exponents_made_ = false;  // used_as_exponent's names, made on first use
  mutable std::set<std::string> exponents_;
  std::vector<Repair> out_;
  std::set<std::string> seen_;
};

// Token counts (the student's names written as the reference's, `names`) and their distance:
// the sum of the differences per token; names_distance over names alone (repair_order.cpp).
std::map<std::string, int> token_counts(const std::string& text, const std::map<std::string, std::string>& names);
int distance(const std::map<std::string, int>& a, const std::map<std::string, int>& b);
int names_distance(const std::map<std::string, int>& a, const std::map<std::string, int>& b);

// The call an offset sits in: "reflect", "pow-exponent" (pow's second argument), ... or "".
std::string enclosing_call(const ShaderView& v, size_t offset);

// The operators, in the order they are tried (repairs.cpp calls them).
void restore_statements(Builder& b);
void restore_loop_headers(Builder& b);  // a for loop's bounds, paired in order
void restore_constants(Builder& b);
void restore_layouts(Builder& b);
void restore_names(Builder& b);
void insert_statements(Builder& b);
void restore_calls(Builder& b);
void add_calls(Builder& b);
void add_terms(Builder& b);
void use_unused_locals(Builder& b);
void add_factors(Builder& b);
void regroup(Builder& b);
void operators(Builder& b);
void matrix_orders(Builder& b);
void inverse_mutants(Builder& b);  // reversed subtraction, reflect's sign and arguments, swaps
void uniform_for_constant(Builder& b);
void unmix(Builder& b);             // mix(a, b, t) made a product or a sum
void removals(Builder& b);          // a term, factor, call, minus or divisor too many
void remove_statements(Builder& b); // a statement that changes a value already made (removals calls it)
// Tried before the statements: where one of these and a statement put back make the same text,
// these say what the mistake is.
void swap_pow_arguments(Builder& b);  // pow()'s base and exponent exchanged
void remove_swizzles(Builder& b);     // a vec3's components reordered

// Each edit inside a statement that has identical copies (the multiple-lights program's
// light functions share their lines, and so do a student's mistakes copied with them)
// is also offered made in every copy, right after itself.
std::vector<Repair> with_copies(const ShaderView& s, std::vector<Repair> repairs);

}  // namespace sc::repair
