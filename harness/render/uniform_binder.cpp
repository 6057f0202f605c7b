#include "render/uniform_binder.h"

#include <algorithm>
#include <climits>
#include <cctype>
#include <cmath>

#include "core/rule_ids.h"
#include "core/text_util.h"
#include "render/binding_plan.h"

namespace sc {
namespace {

// "1 number", "3 numbers": a count with its noun.
std::string count_of(int n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string shape_of(const UniformValue& v) {
  bool all_bool = std::all_of(v.kinds.begin(), v.kinds.end(),
                              [](UniformValue::Scalar k) { return k == UniformValue::Scalar::boolean; });
  const std::string kind = all_bool ? "bool" : "number";
  if (v.outer == 0) return "a single " + kind;
  if (v.inner == 0) return "a list of " + count_of(v.outer, kind);
  return "a list of " + count_of(v.outer, "list") + " of " + std::to_string(v.inner);
}

// What a value of `type` looks like in YAML, for error messages.
std::string expected_shape(const glsl::Type& t, int count) {
  std::string one;
  if (t.is_matrix())
    one = "a list of " + std::to_string(t.cols) + " columns of " + std::to_string(t.rows) + " numbers";
  else if (t.rows == 1)
    one = t.base == glsl::BaseType::bool_ ? "true/false" : "a single number";
  else
    one = "a list of " + count_of(t.rows, t.base == glsl::BaseType::bool_ ? "bool" : "number");
  if (count <= 1) return one;
  return "a list of " + std::to_string(count) + " elements, each " + one;
}

std::string kind_error(const UniformValue& v, const glsl::Type& t) {
  for (size_t i = 0; i < v.values.size(); ++i) {
    double x = v.values[i];
    UniformValue::Scalar k = v.kinds[i];
    switch (t.base) {
      case glsl::BaseType::float_:
        if (k == UniformValue::Scalar::boolean) return "true/false where " + glsl::type_name(t) + " needs numbers";
        break;
      case glsl::BaseType::int_:
        if (k == UniformValue::Scalar::boolean) return "true/false is not an integer (" + glsl::type_name(t) + ")";
        if (k != UniformValue::Scalar::integer) return "'" + std::to_string(x) + "' is not an integer (" + glsl::type_name(t) + ")";
        if (x < INT_MIN || x > INT_MAX) return "value out of range for " + glsl::type_name(t);
        break;
      case glsl::BaseType::uint_:
        if (k == UniformValue::Scalar::boolean) return "true/false is not an integer (" + glsl::type_name(t) + ")";
        if (k != UniformValue::Scalar::integer || x < 0)
          return "a " + glsl::type_name(t) + " needs whole numbers >= 0";
        if (x > UINT_MAX) return "value out of range for " + glsl::type_name(t);
        break;
      case glsl::BaseType::bool_:
        if (k == UniformValue::Scalar::number || (k == UniformValue::Scalar::integer && x != 0 && x != 1))
          return glsl::type_name(t) + " needs true/false (or 0/1)";
        break;
      default:
        return "uniforms of type " + glsl::type_name(t) + " cannot be set from a case file";
    }
  }
  return "";
}

bool shape_fits(const UniformValue& v, const glsl::Type& t, int count) {
  if (count <= 1) {
    if (t.is_matrix()) return v.outer == t.cols && v.inner == t.rows;
    if (t.rows == 1) return v.outer == 0;
    return v.outer == t.rows && v.inner == 0;
  }
  // A whole array.
  if (t.is_matrix()) return false;  // arrays of matrices: bind elements one by one
  if (t.rows == 1) return v.outer == count && v.inner == 0;
  return v.outer == count && v.inner == t.rows;
}

UniformSetting zeros(const std::string& name, const glsl::Type& t, int count) {
  UniformSetting s{name, t, count, std::vector<double>(static_cast<size_t>(count) * t.components(), 0.0)};
  return s;
}

}  // namespace

bool is_texture_sampler(const glsl::Type& t) {
  return t.base == glsl::BaseType::sampler && !t.is_array() && t.name == "sampler2D";
}

bool case_settable(const glsl::Type& t) {
  using glsl::BaseType;
  if (t.is_array() || t.rows < 1 || t.rows > 4 || t.cols < 1 || t.cols > 4) return false;
  switch (t.base) {
    case BaseType::float_: return true;
    case BaseType::int_: case BaseType::uint_: case BaseType::bool_: return t.cols == 1;
    default: return false;
  }
}

std::string value_fit_error(const UniformValue& value, const glsl::Type& type, int array_size) {
  if (value.texture && type.base != glsl::BaseType::sampler)
    return "the program declares " + glsl::type_name(type) + ", not a sampler: a texture only fits a sampler2D";
  if (type.base == glsl::BaseType::sampler && !value.texture)
    return "the program declares " + glsl::type_name(type) +
           ", which takes a texture ({texture: PATH} or {generate: ...}; the case assigns the units), but the case "
           "gives " + shape_of(value);
  if (type.base == glsl::BaseType::sampler)
    return is_texture_sampler(type) && array_size <= 1
               ? ""
               : "the program declares " + glsl::type_name(type) + (array_size > 1 ? " (an array)" : "") +
                     ": only single sampler2D uniforms take textures from a case file";
  if (!case_settable(type)) return "uniforms of type " + glsl::type_name(type) + " cannot be set from a case file";
  bool whole = array_size > 1 && shape_fits(value, type, array_size);
  if (!whole && !shape_fits(value, type, 1)) {
    std::string want = expected_shape(type, 1);
    // shape_fits takes no whole array of matrices: offer only what it takes.
    if (array_size > 1 && type.is_matrix()) want += " (one element: an array of matrices is set element by element)";
    else if (array_size > 1) want += " (or " + expected_shape(type, array_size) + " for the whole array)";
    std::string hint;
    if (type.is_matrix() && value.inner == 0 && value.outer == type.components())
      hint = "; write a matrix as a list of its columns";
    return "the program declares " + glsl::type_name(type) + (array_size > 1 ? "[" + std::to_string(array_size) + "]" : "") +
           ", which needs " + want + ", but the case gives " + shape_of(value) + hint;
  }
  return kind_error(value, type);
}

namespace {

// Lower case, letters and digits only, abbreviations spelt out per word.
std::string canonical_uniform(const std::string& name) {
  static const std::pair<const char*, const char*> kWords[] = {
      {"pos", "position"}, {"dir", "direction"}, {"col", "color"},   {"colour", "color"}, {"norm", "normal"},
      {"amb", "ambient"},  {"diff", "diffuse"},  {"spec", "specular"}, {"mat", "material"}, {"shine", "shininess"}};
  // Split into words at '.', '_', '[', ']' and lower-to-upper changes (lightPos -> light, pos);
  // indices say which element, not what it is: mode[0] ~ mode, lights.position ~ lights[0].position.
  std::vector<std::string> words;
  std::string w;
  for (size_t i = 0; i < name.size(); ++i) {
    char c = name[i];
    if (c == '[') {
      const size_t close = name.find(']', i);
      if (close != std::string::npos && close > i + 1 &&
          name.find_first_not_of("0123456789", i + 1) == close) {
        i = close;
        c = ']';
      }
    }
    bool sep = !std::isalnum(static_cast<unsigned char>(c));
    bool camel = std::isupper(static_cast<unsigned char>(c)) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1]));
    if ((sep || camel) && !w.empty()) words.push_back(w), w.clear();
    if (!sep) w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (!w.empty()) words.push_back(w);
  std::string out;
  for (std::string& x : words) {
    for (const auto& [abbr, full] : kWords)
      if (x == abbr) x = full;
    out += x;
  }
  return out;
}

}  // namespace

bool uniform_names_alike(const std::string& a, const std::string& b) {
  return a != b && canonical_uniform(a) == canonical_uniform(b);
}

std::string likely_uniform(const std::string& name, const std::vector<std::string>& candidates) {
  for (const std::string& c : candidates)
    if (uniform_names_alike(name, c)) return c;
  std::string best = closest_match(name, candidates);
  if (best.empty()) return best;
  // Of the candidates as close as the first, one that is the name with letters added or left
  // off at the end (modes ~ mode, a plural) before one with a letter changed (modes ~ model).
  const size_t d = edit_distance(name, best);
  for (const std::string& c : candidates) {
    const std::string& shorter = c.size() < name.size() ? c : name;
    const std::string& longer = c.size() < name.size() ? name : c;
    if (edit_distance(name, c) == d && longer.compare(0, shorter.size(), shorter) == 0) return c;
  }
  return best;
}

namespace {

void fill_builtin(const ActiveUniform& a, const BuiltinUniforms& builtins, UniformSetting& s) {
  const std::array<double, 16>* m = a.name == "model" ? &builtins.model
                                    : a.name == "view" ? &builtins.view
                                    : a.name == "projection" ? &builtins.projection
                                    : nullptr;
  if (m) s.values.assign(m->begin(), m->end());
  else s.values.assign(builtins.view_pos.begin(), builtins.view_pos.end());
}

// The settings (and sampler units) the plan gives: every settable active uniform gets one.
void make_settings(const std::vector<ActiveUniform>& active, const std::vector<UniformValue>& values,
                   const BindingPlan& plan, const BuiltinUniforms& builtins, Binding& out) {
  for (size_t u = 0; u < active.size(); ++u) {
    const ActiveUniform& a = active[u];
    const UniformBinding& ub = plan.uniforms[u];
    if (a.type.base == glsl::BaseType::sampler) {
      for (size_t i = 0; i < values.size(); ++i) {
        const ValueBinding& vb = plan.values[i];
        if (vb.kind != ValueBinding::Kind::sets || vb.uniform != static_cast<int>(u)) continue;
        out.settings.push_back(UniformSetting{a.name, a.type, 1, {static_cast<double>(values[i].texture->unit)}});
        out.samplers.push_back(SamplerBinding{values[i].texture->unit, i});
      }
      continue;
    }
    if (!case_settable(a.type)) continue;
    UniformSetting setting = zeros(a.name, a.type, a.array_size);
    const size_t per = static_cast<size_t>(a.type.components());
    for (size_t i = 0; i < values.size(); ++i) {
      const ValueBinding& vb = plan.values[i];
      if (vb.kind != ValueBinding::Kind::sets || vb.uniform != static_cast<int>(u) || vb.alias) continue;
      const size_t offset = vb.element < 0 ? 0 : static_cast<size_t>(vb.element) * per;
      std::copy(values[i].values.begin(), values[i].values.end(), setting.values.begin() + offset);
    }
    if (ub.kind == UniformBinding::Kind::builtin) fill_builtin(a, builtins, setting);
    if (ub.value >= 0) {
      const std::vector<double>& v = values[static_cast<size_t>(ub.value)].values;
      std::copy(v.begin(), v.end(), setting.values.begin());
    }
    out.settings.push_back(std::move(setting));
  }
}

std::string did_you_mean_value(const std::string& hint) {
  return hint.empty() ? "" : "; the case sets '" + hint + "': did you mean '" + hint + "'?";
}

// Run's words for what the plan finds: values that do not fit (errors), samplers without a
// texture (errors), uniforms nothing binds and values that bind nothing (warnings).
void add_diagnostics(const std::vector<ActiveUniform>& active, const std::vector<UniformValue>& values,
                     const BindingPlan& plan, const std::string& case_file, const std::string& program_label,
                     const BindContext& context, Diagnostics& out) {
  using VK = ValueBinding::Kind;
  std::vector<std::string> unused_names, unused_textures;
  for (size_t i = 0; i < values.size(); ++i) {
    const UniformValue& v = values[i];
    const ValueBinding& vb = plan.values[i];
    if (vb.kind == VK::misfit || vb.kind == VK::out_of_range)
      out.push_back(make_error(case_file, v.pos.line, v.pos.column, rule_id::kUniformType, v.key_path + ": " + vb.why));
    if (vb.kind != VK::unused) continue;
    unused_names.push_back(v.name);
    if (v.texture) unused_textures.push_back(v.name);
  }
  for (size_t u = 0; u < active.size(); ++u) {
    const UniformBinding& ub = plan.uniforms[u];
    if (ub.kind != UniformBinding::Kind::no_texture) continue;
    Diagnostic d = make_error(case_file, context.uniforms_pos.line, context.uniforms_pos.column, rule_id::kUniformType,
                              "'" + ub.name + "' (" + glsl::type_name(active[u].type) + ") is sampled by " +
                                  program_label +
                                  " but the case gives it no texture (it would read whatever unit 0 holds): add `" +
                                  ub.name + ": {texture: PATH}` or `{generate: ...}` to the uniforms" +
                                  did_you_mean_value(likely_uniform(ub.name, unused_textures)));
    d.subject = ub.name;
    out.push_back(std::move(d));
  }
  for (size_t u = 0; u < active.size(); ++u) {
    const UniformBinding& ub = plan.uniforms[u];
    if (ub.kind != UniformBinding::Kind::unbound) continue;
    Diagnostic d = make_warning(case_file, 0, 0, rule_id::kUnboundUniform,
                                "'" + ub.name + "' (" + glsl::type_name(active[u].type) + ") is used by " +
                                    program_label + " but the case does not bind it; it stays 0" +
                                    did_you_mean_value(likely_uniform(ub.name, unused_names)));
    d.subject = ub.name;
    out.push_back(std::move(d));
  }
  const std::vector<std::string> names = uniform_hint_names(active);
  for (size_t i = 0; i < values.size(); ++i) {
    if (plan.values[i].kind != VK::unused) continue;
    const UniformValue& v = values[i];
    const std::string hint = likely_uniform(v.name, names);
    out.push_back(make_warning(case_file, v.pos.line, v.pos.column, rule_id::kUnusedBinding,
                               v.key_path + ": '" + v.name + "' is not an active uniform of " + program_label +
                                   " (misspelt, or removed by the compiler because the result does not depend on it)" +
                                   (hint.empty() ? "" : "; did you mean '" + hint + "'?")));
  }
}

}  // namespace

Binding bind_uniforms(const std::vector<ActiveUniform>& active, const std::vector<UniformValue>& values,
                      const BuiltinUniforms& builtins, const std::string& case_file,
                      const std::string& program_label,
                      const std::vector<std::pair<std::string, std::string>>& aliases,
                      const BindContext& context) {
  Binding out;
  const BindingPlan plan = plan_bindings(active, values, aliases, context.arrays);
  make_settings(active, values, plan, builtins, out);
  add_diagnostics(active, values, plan, case_file, program_label, context, out.diagnostics);
  return out;
}

}  // namespace sc
