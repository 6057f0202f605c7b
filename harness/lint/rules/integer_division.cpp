// integer-division: `1/2` is 0 in GLSL. glslang folds it (and the conversion to float)
// before the AST exists, so literal divisions are found in the token stream; divisions
// of integer variables whose result becomes a float are found in the AST.
#include <cstdio>
#include <cstdlib>

#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

std::string fmt_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

bool is_int_literal(const Token& t, long long& value) {
  if (t.kind != Token::Kind::number) return false;
  if (t.text.find_first_of(".eEfF") != std::string::npos && t.text.compare(0, 2, "0x") != 0) return false;
  value = std::strtoll(t.text.c_str(), nullptr, 0);
  return true;
}

bool starts_integer_statement(const std::vector<Token>& toks, size_t i) {
  // Walk back to the start of the statement and look at its type keyword.
  while (i > 0) {
    const std::string& x = toks[i - 1].text;
    if (x == ";" || x == "{" || x == "}") break;
    --i;
  }
  while (i < toks.size() && (toks[i].text == "const" || toks[i].text == "highp" || toks[i].text == "mediump"))
    ++i;
  if (i >= toks.size()) return false;
  const std::string& t = toks[i].text;
  return t == "int" || t == "uint" || t.compare(0, 4, "ivec") == 0 || t.compare(0, 4, "uvec") == 0;
}

class IntegerDivision : public Rule {
 public:
  const char* id() const override { return "integer-division"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "integer division that truncates where a float was meant (1/2 is 0)"; }
  const char* help() const override {
    return "Both operands are integers, so the division truncates: 1/2 is 0 and 1/3*x is 0. Write float literals "
           "(1.0/2.0) or convert an operand: float(i) / 2.0.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    const auto& toks = unit.scan.tokens;
    for (size_t i = 1; i + 1 < toks.size(); ++i) {
      if (toks[i].text != "/") continue;
      long long a, b;
      if (!is_int_literal(toks[i - 1], a) || !is_int_literal(toks[i + 1], b)) continue;
      if (i >= 2 && (toks[i - 2].text == "." || toks[i - 2].text == "*" || toks[i - 2].text == "/")) continue;
      if (b == 0 || a % b == 0) continue;  // division by zero is a compile error; exact results are fine
      if (starts_integer_statement(toks, i)) continue;
      out.add(unit, toks[i].line, toks[i].column,
              "integer division " + toks[i - 1].text + "/" + toks[i + 1].text + " is " + std::to_string(a / b) +
                  ", not " + fmt_double(static_cast<double>(a) / b) +
                  "; write " + toks[i - 1].text + ".0/" + toks[i + 1].text + ".0");
    }
    TIntermNode* root = unit.root();
    if (!root) return;
    walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>& parents) {
      auto* b = n->getAsBinaryNode();
      if (!b || b->getOp() != EOpDiv || parents.empty()) return true;
      TBasicType t = b->getType().getBasicType();
      if (t != EbtInt && t != EbtUint) return true;
      TIntermNode* p = parents.back();
      bool to_float = false;
      if (auto* u = p->getAsUnaryNode())
        to_float = u->getOp() == EOpConvIntToFloat || u->getOp() == EOpConvUintToFloat;
      if (auto* a = p->getAsAggregate())
        to_float = a->getType().getBasicType() == EbtFloat && a->getOp() >= EOpConstructGuardStart &&
                   a->getOp() <= EOpConstructGuardEnd;
      if (!to_float) return true;
      const TSourceLoc& loc = b->getLoc();
      out.add(unit, loc.line, loc.column,
              "integer division converted to float: the fraction is lost before the conversion; "
              "divide as float, e.g. float(a) / float(b)");
      return true;
    });
  }
};

}  // namespace
std::unique_ptr<Rule> make_integer_division_rule() { return std::make_unique<IntegerDivision>(); }
}  // namespace sc::lint
