// What each local variable (and each member and component of one) holds as a function runs,
// for the rules that judge a value by where it came from (pow-unclamped-base: "may be negative";
// unnormalized-direction: "may not be unit length"; float-equality: "computed"). A rule says
// what an expression's value is (a word, "" when nothing is known) and is called at every call
// (and binary operator) with the locals' values at that point; the walk follows assignments in
// order, joins the branches of an if, and runs a loop body twice so that what one iteration
// assigns reaches the next one's reads.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "lint/frontend/ast.h"

namespace sc::lint {

class ValueFlow {
 public:
  // What a local, a member of a local struct or a component of a local vector holds: its
  // symbol id and the path ("" for the whole variable, "spec" for t.spec, "a.b" for t.a.b,
  // "#1" for v.y, "n#0" for t.n.x).
  using Slot = std::pair<int, std::string>;
  using State = std::map<Slot, std::string>;  // slot -> its value's word

  explicit ValueFlow(const TranslationUnit& ast) : ast_(ast) {}
  virtual ~ValueFlow() = default;
  void function(const FunctionDecl& f);

 protected:
  // The word for `e`'s value; "" when nothing is known.
  virtual std::string value_of(const Expr* e, const State& s) const = 0;
  // The word after a compound assignment (+=, -=, ...) or an increment/decrement of `target`.
  virtual std::string updated(const Expr& update, const Expr* target, const State& s) const = 0;
  // What a local holds after an if whose branches left `a` and `b` in it.
  virtual std::string join(const std::string& a, const std::string& b) const { return a.empty() ? b : a; }
  // Every call, after its arguments were walked, with the state before the call.
  virtual void at_call(const Expr& call, const State& s) = 0;
  // Every binary operator (a == b, a + b ...), after its operands were walked.
  virtual void at_binary(const Expr&, const State&) {}

  const TranslationUnit& ast() const { return ast_; }
  // The word `e` holds when it is a local, a member of one (t.spec) or a swizzle of one (v.y):
  // that member's or component's word, else that of the nearest enclosing member or variable
  // assigned whole; a vector read whole joins in what its components were given since. False
  // for anything else.
  bool held(const Expr* e, const State& s, std::string& word) const;
  // The conditions known to hold where the walk is: those of the enclosing ifs' then branches
  // and ternaries' first choices, each && split into its parts; negated, each || split, those
  // of the enclosing else branches and ternaries' second choices, and, after an
  // `if (c) return ...;` (or discard, break, continue) without else, c for the rest of the block.
  struct Held {
    const Expr* condition;
    bool negated;  // what holds is !condition
  };
  const std::vector<Held>& holding() const { return holding_; }

 private:
  void hold(const Expr* condition, bool negated = false);
  void assign(const Expr* target, const std::string& value, State& s);
  void write(const Slot& slot, bool whole, const std::string& value, State& s);
  void expr(const Expr* e, State& s);
  void expr_in_target(const Expr* e, State& s);
  void stmt(const Stmt* st, State& s);
  State merge(const State& a, const State& b) const;

  const TranslationUnit& ast_;
  std::vector<Held> holding_;
};

}  // namespace sc::lint
