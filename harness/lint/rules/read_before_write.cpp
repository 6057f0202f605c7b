// read-before-write: a local variable (or an `out` parameter) read before anything is
// written to it has an undefined value. glslang never reports it; Mesa warns but
// ignores control flow. This check follows evaluation order through each function
// (right side of an assignment before its target, loop bodies in order) and treats
// any write on any path before the read as enough, so it misses some cases but does
// not flag `float x; if (c) x = 1.0; else x = 2.0; use(x);`.
#include <map>
#include <set>

#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

class Walker {
 public:
  Walker(const StageUnit& unit, Findings& out, const std::map<std::string, std::vector<bool>>& out_params)
      : unit_(unit), out_(out), out_params_(out_params) {}

  void tracked_params(TIntermAggregate* fn) {
    auto& seq = fn->getSequence();
    if (seq.empty()) return;
    if (auto* params = seq[0]->getAsAggregate())
      for (TIntermNode* p : params->getSequence())
        if (auto* s = p->getAsSymbolNode())
          if (s->getQualifier().storage == EvqOut) out_params_ids_.insert(s->getId());
  }

  void visit(TIntermNode* n) {
    if (!n) return;
    if (auto* s = n->getAsSymbolNode()) { read(s); return; }
    if (auto* b = n->getAsBinaryNode()) {
      if (is_assignment(b->getOp())) {
        visit(b->getRight());
        if (b->getOp() != EOpAssign) visit_lvalue(b->getLeft(), true);
        else visit_lvalue(b->getLeft(), false);
        return;
      }
      visit(b->getLeft());
      visit(b->getRight());
      return;
    }
    if (auto* u = n->getAsUnaryNode()) {
      TOperator op = u->getOp();
      if (op == EOpPostIncrement || op == EOpPostDecrement || op == EOpPreIncrement || op == EOpPreDecrement) {
        visit_lvalue(u->getOperand(), true);
        return;
      }
      visit(u->getOperand());
      return;
    }
    if (auto* a = n->getAsAggregate()) {
      auto& args = a->getSequence();
      const std::vector<bool>* outs = nullptr;
      if (a->getOp() == EOpFunctionCall) {
        auto it = out_params_.find(a->getName().c_str());
        if (it != out_params_.end()) outs = &it->second;
      }
      for (size_t i = 0; i < args.size(); ++i) {
        if (outs && i < outs->size() && (*outs)[i]) visit_lvalue(args[i], false);
        else visit(args[i]);
      }
      return;
    }
    if (auto* s = n->getAsSelectionNode()) {
      visit(s->getCondition());
      visit(s->getTrueBlock());
      visit(s->getFalseBlock());
      return;
    }
    if (auto* l = n->getAsLoopNode()) {
      if (l->testFirst()) visit(l->getTest());
      visit(l->getBody());
      visit(l->getTerminal());
      if (!l->testFirst()) visit(l->getTest());
      return;
    }
    if (auto* br = n->getAsBranchNode()) { visit(br->getExpression()); return; }
    if (auto* sw = n->getAsSwitchNode()) {
      visit(sw->getCondition());
      visit(sw->getBody());
      return;
    }
  }

 private:
  bool tracked(TIntermSymbol* s) const {
    return s->getQualifier().storage == EvqTemporary || out_params_ids_.count(s->getId());
  }

  void read(TIntermSymbol* s) {
    if (!tracked(s) || written_.count(s->getId()) || reported_.count(s->getId())) return;
    reported_.insert(s->getId());
    const TSourceLoc& loc = s->getLoc();
    std::string name = symbol_name(s);
    out_.add(unit_, loc.line, token_column(unit_, loc.line, loc.column, name),
             "'" + name + "' is read before anything is written to it: its value is undefined");
  }

  // An assignment target: index expressions inside it are reads; the variable itself
  // is read too for compound assignments and ++/--, then counts as written (a write to
  // one component or member counts, to stay quiet about partial initialisation).
  void visit_lvalue(TIntermNode* n, bool also_read) {
    if (auto* s = n->getAsSymbolNode()) {
      if (also_read) read(s);
      written_.insert(s->getId());
      return;
    }
    if (auto* b = n->getAsBinaryNode()) {
      if (b->getOp() == EOpIndexIndirect) visit(b->getRight());
      if (b->getOp() == EOpIndexDirect || b->getOp() == EOpIndexIndirect || b->getOp() == EOpIndexDirectStruct ||
          b->getOp() == EOpVectorSwizzle) {
        visit_lvalue(b->getLeft(), also_read);
        return;
      }
    }
    visit(n);
  }

  const StageUnit& unit_;
  Findings& out_;
  const std::map<std::string, std::vector<bool>>& out_params_;
  std::set<long long> written_, reported_, out_params_ids_;
};

class ReadBeforeWrite : public Rule {
 public:
  const char* id() const override { return "read-before-write"; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override { return "a local variable or out parameter read before anything is written to it"; }
  const char* help() const override {
    return "The variable is read before any statement writes it, so its value is undefined (often 0 on one "
           "driver and garbage on another). Initialise it where it is declared.";
  }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    TIntermNode* root = unit.root();
    if (!root) return;
    std::map<std::string, std::vector<bool>> out_params = out_parameters(root);
    for (TIntermAggregate* fn : function_definitions(root)) {
      Walker w(unit, out, out_params);
      w.tracked_params(fn);
      w.visit(function_body(fn));
    }
  }
};

}  // namespace
std::unique_ptr<Rule> make_read_before_write_rule() { return std::make_unique<ReadBeforeWrite>(); }
}  // namespace sc::lint
