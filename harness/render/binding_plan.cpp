#include "render/binding_plan.h"

#include <climits>
#include <cstdlib>

namespace sc {
namespace {

using VK = ValueBinding::Kind;
using UK = UniformBinding::Kind;

// k for `base` + "[k]", INT_MAX for an index too big for an int; -1 when `name` is not that form.
int element_index(const std::string& name, const std::string& base) {
  if (name.size() < base.size() + 3 || name.compare(0, base.size() + 1, base + "[") != 0 || name.back() != ']')
    return -1;
  const std::string idx = name.substr(base.size() + 1, name.size() - base.size() - 2);
  if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos) return -1;
  const long long e = std::strtoll(idx.c_str(), nullptr, 10);  // saturates at LLONG_MAX
  return e > INT_MAX ? INT_MAX : static_cast<int>(e);
}

// An element past the size the shaders declare (pointLights[4] of pointLights[NR_POINT_LIGHTS]):
// out of range whatever GL reports active. "" when the value names no such element.
std::string past_declared_size(const UniformValue& v, const DeclaredArrays& arrays) {
  const size_t open = v.name.find('[');
  if (open == std::string::npos) return "";
  const auto decl = arrays.find(v.name.substr(0, open));
  const size_t close = v.name.find(']', open);
  if (decl == arrays.end() || close == std::string::npos || decl->second.size <= 0) return "";
  const std::string idx = v.name.substr(open + 1, close - open - 1);
  if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos) return "";
  if (idx.size() < 10 && std::stol(idx) < decl->second.size) return "";
  const DeclaredArray& d = decl->second;
  return "index " + idx + " is out of range: the program declares '" + decl->first + "[" + d.written + "]'" +
         (d.written != std::to_string(d.size) ? " (" + d.written + " = " + std::to_string(d.size) + ")" : "") +
         ", elements 0 to " + std::to_string(d.size - 1);
}

// Whether `v` names active uniform `a` (index `u`); if so, fills `out` with what it does.
bool match_value(const ActiveUniform& a, int u, const UniformValue& v, const DeclaredArrays& arrays,
                 ValueBinding& out) {
  const std::string base = array_base_name(a);
  const bool sampler = a.type.base == glsl::BaseType::sampler;
  int element = -1;
  if (v.name == a.name && a.array_size > 1 && !sampler) {
    element = 0;  // "weights[0]", GL's own name of the array, is its element 0 as "weights[1]" is element 1
  } else if (v.name == a.name || v.name == base) {
    // A whole array by its base name, or one value for its element 0.
    if (a.array_size > 1 && !sampler && value_fit_error(v, a.type, 1).empty()) element = 0;
  } else if (a.array_size > 1 && !sampler && (element = element_index(v.name, base)) >= 0) {
    if (element >= a.array_size) {
      const auto decl = arrays.find(base);
      if (decl != arrays.end() && element < decl->second.size) return false;  // declared, but not read
      out = {VK::out_of_range, u, element, false,
             "index " + v.name.substr(base.size() + 1, v.name.size() - base.size() - 2) + " is out of range: '" +
                 base + "' has " + std::to_string(a.array_size) + " elements"};
      return true;
    }
  } else {
    return false;
  }
  std::string why = value_fit_error(v, a.type, element < 0 ? a.array_size : 1);
  out = {why.empty() ? VK::sets : VK::misfit, u, element, false, std::move(why)};
  return true;
}

// The value an alias gives `a` when nothing else reaches it, or -1.
int alias_value(const ActiveUniform& a, const std::vector<UniformValue>& values, const UniformAliases& aliases) {
  for (const auto& [x, y] : aliases) {
    const std::string* other = a.name == x ? &y : a.name == y ? &x : nullptr;
    if (!other) continue;
    for (size_t i = 0; i < values.size(); ++i)
      if (values[i].name == *other && value_fit_error(values[i], a.type, a.array_size).empty())
        return static_cast<int>(i);
  }
  return -1;
}

// The elements of array `u` that none of the values reach.
std::vector<int> unset_elements(const ActiveUniform& a, int u, const std::vector<ValueBinding>& values) {
  if (a.array_size <= 1) return {};
  std::vector<bool> reached(static_cast<size_t>(a.array_size), false);
  for (const ValueBinding& v : values) {
    if (v.uniform != u || (v.kind != VK::sets && v.kind != VK::misfit)) continue;
    if (v.element < 0) return {};
    reached[static_cast<size_t>(v.element)] = true;
  }
  std::vector<int> out;
  for (int e = 0; e < a.array_size; ++e)
    if (!reached[static_cast<size_t>(e)]) out.push_back(e);
  return out;
}

UniformBinding plan_uniform(const std::vector<ActiveUniform>& active, int u, const std::vector<UniformValue>& values,
                            std::vector<ValueBinding>& outcomes, const UniformAliases& aliases) {
  const ActiveUniform& a = active[static_cast<size_t>(u)];
  UniformBinding b;
  b.name = a.array_size > 1 ? array_base_name(a) : a.name;
  bool matched = false;
  for (const ValueBinding& v : outcomes) matched = matched || (v.uniform == u && v.kind != VK::out_of_range);
  if (a.type.base == glsl::BaseType::sampler) {
    b.kind = matched ? UK::set : UK::no_texture;
  } else if (!case_settable(a.type)) {
    b.kind = UK::not_settable;
  } else if (matched) {
    b.kind = UK::set;
    b.unset_elements = unset_elements(a, u, outcomes);
  } else if (is_builtin_uniform(a)) {
    b.kind = UK::builtin;
  } else if ((b.value = alias_value(a, values, aliases)) >= 0) {
    b.kind = UK::set;
    ValueBinding& v = outcomes[static_cast<size_t>(b.value)];
    if (v.kind == VK::unused) v = {VK::sets, u, -1, true, ""};
  }
  return b;
}

}  // namespace

std::string array_base_name(const ActiveUniform& a) {
  const std::string suffix = "[0]";
  if (a.name.size() > suffix.size() && a.name.compare(a.name.size() - suffix.size(), suffix.size(), suffix) == 0)
    return a.name.substr(0, a.name.size() - suffix.size());
  return a.name;
}

const char* builtin_uniform_type(const std::string& name) {
  if (name == "model" || name == "view" || name == "projection") return "mat4";
  return name == "viewPos" ? "vec3" : "";
}

bool is_builtin_uniform(const ActiveUniform& a) {
  const std::string type = builtin_uniform_type(a.name);
  return a.array_size == 1 && !type.empty() && glsl::type_name(a.type) == type;
}

std::vector<std::string> uniform_hint_names(const std::vector<ActiveUniform>& active) {
  std::vector<std::string> out;
  for (const ActiveUniform& a : active) out.push_back(a.array_size > 1 ? array_base_name(a) : a.name);
  return out;
}

BindingPlan plan_bindings(const std::vector<ActiveUniform>& active, const std::vector<UniformValue>& values,
                          const UniformAliases& aliases, const DeclaredArrays& arrays) {
  BindingPlan plan;
  plan.values.resize(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    std::string why = past_declared_size(values[i], arrays);
    if (!why.empty()) plan.values[i] = {VK::out_of_range, -1, -1, false, std::move(why)};
  }
  for (size_t u = 0; u < active.size(); ++u)
    for (size_t i = 0; i < values.size(); ++i) {
      ValueBinding& v = plan.values[i];
      if (v.kind == VK::unused) match_value(active[u], static_cast<int>(u), values[i], arrays, v);
    }
  for (size_t u = 0; u < active.size(); ++u)
    plan.uniforms.push_back(plan_uniform(active, static_cast<int>(u), values, plan.values, aliases));
  return plan;
}

}  // namespace sc
