#include "lint/rules/binding_util.h"

#include "lint/ast_util.h"

namespace sc::lint {
namespace {

// Whether `path` ("[2].atten.constant", "" for the variable itself) names a part of a
// variable of type `t`: members of structs, indices inside the declared sizes.
bool path_in_type(Type t, const std::string& path) {
  size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1 || !t.is_array()) return false;
      const std::string idx = path.substr(i + 1, close - i - 1);
      if (idx.size() > 9 || idx.find_first_not_of("0123456789") != std::string::npos) return false;
      if (t.array.front() > 0 && std::stoi(idx) >= t.array.front()) return false;
      t = t.element();
      i = close + 1;
    } else if (path[i] == '.') {
      const size_t end = path.find_first_of(".[", i + 1);
      const std::string member = path.substr(i + 1, end == std::string::npos ? std::string::npos : end - i - 1);
      if (t.is_array() || !t.fields || t.fields->is_block) return false;
      const int f = t.fields->field_index(member);
      if (f < 0) return false;
      t = t.fields->fields[static_cast<size_t>(f)].type;
      i = end == std::string::npos ? path.size() : end;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

DeclaredName find_declared(const BindingContext& ctx, const std::string& name) {
  for (const ReflectedUniform& m : ctx.block_members)
    if (m.name == name || m.name == name + "[0]") return {DeclaredName::Kind::block_member, m.block};
  const std::string top = top_level_name(name);
  for (const StageUnit* u : {ctx.vertex, ctx.fragment}) {
    if (!u || !u->ast()) continue;
    for (const Symbol* s : u->ast()->globals) {
      if (s->qualifiers.storage != Storage::uniform) continue;
      if (s->is_block() && (s->name == top || s->type.name == top))  // a named block's instance or its block name
        return {DeclaredName::Kind::block_member, s->type.name};
      if (s->name != top || s->is_block()) continue;
      if (s->kind == SymbolKind::block_member && s->block) return {DeclaredName::Kind::block_member, s->block->type.name};
      if (path_in_type(s->type, name.substr(top.size()))) return {DeclaredName::Kind::uniform, ""};
    }
  }
  return {};
}

const Symbol* uniform_declaration(const BindingContext& ctx, const std::string& name, const StageUnit*& where) {
  const std::string top = top_level_name(name);
  for (const StageUnit* s : {ctx.fragment, ctx.vertex})
    if (s && s->ast())
      if (const Symbol* decl = find_global(*s->ast(), top, {Storage::uniform})) {
        where = s;
        return decl;
      }
  return nullptr;
}

}  // namespace sc::lint
