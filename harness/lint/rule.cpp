#include "lint/rule.h"

#include <glslang/MachineIndependent/localintermediate.h>

namespace sc::lint {

TIntermNode* StageUnit::root() const {
  if (!parsed || !shader || !shader->getIntermediate()) return nullptr;
  return shader->getIntermediate()->getTreeRoot();
}

int token_column(const StageUnit& unit, int line, int column, const std::string& word) {
  int best = 0, any = 0;
  for (const Token& t : unit.scan.tokens) {
    if (t.line != line || t.text != word) continue;
    if (!any) any = t.column;
    if (t.column <= column || column <= 0) best = t.column;
  }
  return best ? best : (any ? any : column);
}

void Findings::add(const StageUnit& unit, int expanded_line, int column, const std::string& message) {
  Origin o = unit.source.origin(expanded_line);
  out_.push_back(Diagnostic{unit.source.files[o.file], o.line, column, rule_.default_severity(), rule_.id(), message});
}

void Findings::add_in_file(const std::string& file, int line, int column, const std::string& message) {
  out_.push_back(Diagnostic{file, line, column, rule_.default_severity(), rule_.id(), message});
}

}  // namespace sc::lint
