#include "lint/ast_util.h"

namespace sc::lint {

using namespace glslang;

namespace {

void walk_rec(TIntermNode* n, const Visitor& visit, std::vector<TIntermNode*>& parents) {
  if (!n) return;
  if (!visit(n, parents)) return;
  parents.push_back(n);
  if (auto* a = n->getAsAggregate()) {
    for (TIntermNode* c : a->getSequence()) walk_rec(c, visit, parents);
  } else if (auto* b = n->getAsBinaryNode()) {
    walk_rec(b->getLeft(), visit, parents);
    walk_rec(b->getRight(), visit, parents);
  } else if (auto* u = n->getAsUnaryNode()) {
    walk_rec(u->getOperand(), visit, parents);
  } else if (auto* s = n->getAsSelectionNode()) {
    walk_rec(s->getCondition(), visit, parents);
    walk_rec(s->getTrueBlock(), visit, parents);
    walk_rec(s->getFalseBlock(), visit, parents);
  } else if (auto* l = n->getAsLoopNode()) {
    walk_rec(l->getTest(), visit, parents);
    walk_rec(l->getBody(), visit, parents);
    walk_rec(l->getTerminal(), visit, parents);
  } else if (auto* br = n->getAsBranchNode()) {
    walk_rec(br->getExpression(), visit, parents);
  } else if (auto* sw = n->getAsSwitchNode()) {
    walk_rec(sw->getCondition(), visit, parents);
    walk_rec(sw->getBody(), visit, parents);
  }
  parents.pop_back();
}

}  // namespace

void walk(TIntermNode* root, const Visitor& visit) {
  std::vector<TIntermNode*> parents;
  walk_rec(root, visit, parents);
}

std::vector<TIntermAggregate*> function_definitions(TIntermNode* root) {
  std::vector<TIntermAggregate*> out;
  auto* seq = root ? root->getAsAggregate() : nullptr;
  if (!seq) return out;
  for (TIntermNode* c : seq->getSequence())
    if (auto* a = c->getAsAggregate())
      if (a->getOp() == EOpFunction) out.push_back(a);
  return out;
}

TIntermNode* function_body(TIntermAggregate* fn) {
  auto& seq = fn->getSequence();
  return seq.size() >= 2 ? seq[1] : nullptr;
}

std::string function_name(const TIntermAggregate* fn) {
  std::string n = fn->getName().c_str();
  return n.substr(0, n.find('('));
}

TIntermSymbol* base_symbol(TIntermNode* node) {
  while (node) {
    if (auto* s = node->getAsSymbolNode()) return s;
    auto* b = node->getAsBinaryNode();
    if (!b) return nullptr;
    switch (b->getOp()) {
      case EOpIndexDirect:
      case EOpIndexIndirect:
      case EOpIndexDirectStruct:
      case EOpVectorSwizzle:
        node = b->getLeft();
        break;
      default:
        return nullptr;
    }
  }
  return nullptr;
}

std::string symbol_name(const TIntermSymbol* s) { return s ? s->getName().c_str() : ""; }

bool is_assignment(TOperator op) {
  switch (op) {
    case EOpAssign: case EOpAddAssign: case EOpSubAssign: case EOpMulAssign: case EOpVectorTimesMatrixAssign:
    case EOpVectorTimesScalarAssign: case EOpMatrixTimesScalarAssign: case EOpMatrixTimesMatrixAssign:
    case EOpDivAssign: case EOpModAssign: case EOpAndAssign: case EOpInclusiveOrAssign:
    case EOpExclusiveOrAssign: case EOpLeftShiftAssign: case EOpRightShiftAssign:
      return true;
    default:
      return false;
  }
}

bool is_constant_node(TIntermNode* node) { return node && node->getAsConstantUnion() != nullptr; }

bool constant_value(TIntermNode* node, double& out) {
  auto* c = node ? node->getAsConstantUnion() : nullptr;
  if (!c || c->getConstArray().size() < 1) return false;
  const TConstUnion& u = c->getConstArray()[0];
  switch (u.getType()) {
    case EbtFloat: case EbtDouble: out = u.getDConst(); return true;
    case EbtInt: out = u.getIConst(); return true;
    case EbtUint: out = u.getUConst(); return true;
    case EbtBool: out = u.getBConst() ? 1 : 0; return true;
    default: return false;
  }
}

std::vector<TIntermSymbol*> linker_objects(TIntermNode* root) {
  std::vector<TIntermSymbol*> out;
  auto* seq = root ? root->getAsAggregate() : nullptr;
  if (!seq) return out;
  for (TIntermNode* c : seq->getSequence())
    if (auto* a = c->getAsAggregate())
      if (a->getOp() == EOpLinkerObjects)
        for (TIntermNode* o : a->getSequence())
          if (auto* s = o->getAsSymbolNode()) out.push_back(s);
  return out;
}

const TIntermSymbol* find_linker_object(TIntermNode* root, const std::string& name) {
  for (TIntermSymbol* s : linker_objects(root))
    if (symbol_name(s) == name) return s;
  return nullptr;
}

bool any_node(TIntermNode* node, const std::function<bool(TIntermNode*)>& pred) {
  bool found = false;
  walk(node, [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
    if (found) return false;
    if (pred(n)) { found = true; return false; }
    return true;
  });
  return found;
}

std::vector<TIntermAggregate*> reachable_functions(TIntermNode* root) {
  std::map<std::string, TIntermAggregate*> by_name;
  for (TIntermAggregate* fn : function_definitions(root)) by_name[fn->getName().c_str()] = fn;
  std::vector<TIntermAggregate*> out;
  std::set<std::string> seen{"main("};
  std::vector<std::string> todo{"main("};
  while (!todo.empty()) {
    std::string name = todo.back();
    todo.pop_back();
    auto it = by_name.find(name);
    if (it == by_name.end()) continue;
    out.push_back(it->second);
    walk(function_body(it->second), [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
      if (auto* a = n->getAsAggregate())
        if (a->getOp() == EOpFunctionCall && seen.insert(a->getName().c_str()).second)
          todo.push_back(a->getName().c_str());
      return true;
    });
  }
  return out;
}

std::map<std::string, std::vector<bool>> out_parameters(TIntermNode* root) {
  std::map<std::string, std::vector<bool>> out_params;
  for (TIntermAggregate* fn : function_definitions(root)) {
    std::vector<bool> outs;
    auto& seq = fn->getSequence();
    if (!seq.empty())
      if (auto* params = seq[0]->getAsAggregate())
        for (TIntermNode* p : params->getSequence()) {
          auto* t = p->getAsTyped();
          TStorageQualifier q = t ? t->getQualifier().storage : EvqTemporary;
          outs.push_back(q == EvqOut || q == EvqInOut);
        }
    out_params[fn->getName().c_str()] = outs;
  }
  return out_params;
}

GlobalUse global_use(TIntermNode* root) {
  GlobalUse use;
  // Which parameters of each user function are out/inout, to treat call arguments as writes.
  std::map<std::string, std::vector<bool>> out_params = out_parameters(root);
  for (TIntermAggregate* fn : reachable_functions(root)) {
    std::set<TIntermSymbol*> lvalues;
    walk(function_body(fn), [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
      if (auto* b = n->getAsBinaryNode()) {
        if (is_assignment(b->getOp()))
          if (TIntermSymbol* s = base_symbol(b->getLeft())) {
            use.written.insert(symbol_name(s));
            // `x += 1` reads x as well; a plain `x = ...` or `x.y = ...` does not.
            if (b->getOp() == EOpAssign) lvalues.insert(s);
          }
      } else if (auto* u = n->getAsUnaryNode()) {
        TOperator op = u->getOp();
        if (op == EOpPostIncrement || op == EOpPostDecrement || op == EOpPreIncrement || op == EOpPreDecrement)
          if (TIntermSymbol* s = base_symbol(u->getOperand())) use.written.insert(symbol_name(s));
      } else if (auto* a = n->getAsAggregate()) {
        if (a->getOp() == EOpFunctionCall) {
          auto it = out_params.find(a->getName().c_str());
          auto& args = a->getSequence();
          for (size_t i = 0; it != out_params.end() && i < args.size() && i < it->second.size(); ++i)
            if (it->second[i])
              if (TIntermSymbol* s = base_symbol(args[i])) {
                use.written.insert(symbol_name(s));
                lvalues.insert(s);
              }
        }
      } else if (auto* s = n->getAsSymbolNode()) {
        if (!lvalues.count(s)) {
          std::string name = symbol_name(s);
          if (use.read.insert(name).second) use.first_read[name] = s->getLoc();
        }
      }
      return true;
    });
  }
  return use;
}

std::map<long long, std::vector<TIntermTyped*>> local_definitions(TIntermNode* root) {
  std::map<long long, std::vector<TIntermTyped*>> defs;
  walk(root, [&](TIntermNode* n, const std::vector<TIntermNode*>&) {
    if (auto* b = n->getAsBinaryNode())
      if (b->getOp() == EOpAssign)
        if (auto* s = b->getLeft()->getAsSymbolNode())
          if (s->getQualifier().storage == EvqTemporary) defs[s->getId()].push_back(b->getRight());
    return true;
  });
  return defs;
}

}  // namespace sc::lint
