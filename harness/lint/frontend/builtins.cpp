#include "lint/frontend/builtins.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

namespace sc::lint {
namespace {

// Where a declaration exists: the stages, and per profile the first and last version.
struct Availability {
  unsigned char stages;                 // bit per Stage, in Stage's order
  short core_lo, core_hi, compat_lo, compat_hi, es_lo, es_hi;  // 0: none

  bool has(const BuiltinTarget& t) const {
    if (!(stages & (1u << static_cast<unsigned>(t.stage)))) return false;
    short lo = core_lo, hi = core_hi;
    if (t.profile == "es") lo = es_lo, hi = es_hi;
    else if (t.profile == "compatibility") lo = compat_lo, hi = compat_hi;
    int v = t.profile == "es" ? t.version : std::min(std::max(t.version, 110), 460);
    return lo != 0 && lo <= v && v <= hi;
  }
};

// The rows of builtin_table.inc: {name, stages, core, compatibility and ES versions, types}, the
// types as GLSL spells them (genF, genD, genI, genU, genB stand for the scalar and the vectors
// of 2, 3 and 4 components).
struct RawFunction {
  const char* name;
  unsigned char stages;
  short v[6];
  const char* result;
  const char* params;
};
struct RawVariable {
  const char* name;
  unsigned char stages;
  short v[6];
  const char* type;
  Storage storage;
  int value;
};

#include "lint/frontend/builtin_table.inc"

const RawFunction kFunctions[] = {SC_BUILTIN_FUNCTIONS};
const RawVariable kVariables[] = {SC_BUILTIN_VARIABLES};
const char* const kExtensionNames[] = {SC_BUILTIN_EXTENSION_NAMES};

Availability availability(unsigned char stages, const short (&v)[6]) {
  return Availability{stages, v[0], v[1], v[2], v[3], v[4], v[5]};
}

// --- types as the table spells them ----------------------------------------------------------

std::deque<StructInfo>& struct_storage() {
  static std::deque<StructInfo> s;  // the built-in structs and blocks (gl_LightSource, gl_in): never freed
  return s;
}

const char* gen_member(std::string_view family, int size) {
  static const char* const names[][4] = {{"float", "vec2", "vec3", "vec4"},   {"double", "dvec2", "dvec3", "dvec4"},
                                         {"int", "ivec2", "ivec3", "ivec4"},  {"uint", "uvec2", "uvec3", "uvec4"},
                                         {"bool", "bvec2", "bvec3", "bvec4"}};
  const char* families = "FDIUB";
  const char* f = family.size() == 1 ? std::strchr(families, family[0]) : nullptr;
  return f ? names[f - families][size - 1] : nullptr;
}

bool is_generic(std::string_view t) { return t.size() == 4 && t.substr(0, 3) == "gen"; }

// "vec4", "float[]", "genF" (with `size`), "{vec4 ambient;float x}[32]", "gl_PerVertex{...}[]".
Type parse_type(std::string_view s, int size) {
  Type t;
  size_t brace = s.find('{');
  size_t end_of_base;
  if (brace != std::string_view::npos) {
    size_t close = s.rfind('}');
    struct_storage().emplace_back();
    StructInfo* info = &struct_storage().back();
    info->name = std::string(s.substr(0, brace));
    info->is_block = !info->name.empty();
    std::string_view members = s.substr(brace + 1, close - brace - 1);
    while (!members.empty()) {
      size_t semi = members.find(';');
      std::string_view m = members.substr(0, semi);
      size_t space = m.rfind(' ');
      Field f;
      f.name = std::string(m.substr(space + 1));
      f.type = parse_type(m.substr(0, space), size);
      info->fields.push_back(std::move(f));
      if (semi == std::string_view::npos) break;
      members.remove_prefix(semi + 1);
    }
    t.base = BaseType::struct_;
    t.fields = info;
    t.name = info->name;
    end_of_base = close + 1;
  } else {
    end_of_base = std::min(s.find('['), s.size());
    std::string_view word = s.substr(0, end_of_base);
    if (is_generic(word)) word = gen_member(word.substr(3), size);
    builtin_type(word, t);
  }
  for (size_t k = end_of_base; k < s.size() && s[k] == '[';) {
    size_t close = s.find(']', k);
    t.array.push_back(std::atoi(std::string(s.substr(k + 1, close - k - 1)).c_str()));
    k = close + 1;
  }
  return t;
}

// One concrete overload: a row with its genType expanded to one size.
struct Signature {
  Availability where;
  Type result;
  std::vector<Type> params;
  std::vector<bool> writes;
};

struct Tables {
  std::unordered_map<std::string, std::vector<Signature>> functions;
  std::unordered_set<std::string> extension_names;
};

const Tables& tables() {
  static const Tables t = [] {
    Tables out;
    for (const RawFunction& f : kFunctions) {
      std::vector<std::string_view> params;
      std::string_view all = f.params;
      while (!all.empty()) {
        size_t comma = all.find(',');
        params.push_back(all.substr(0, comma));
        if (comma == std::string_view::npos) break;
        all.remove_prefix(comma + 1);
      }
      bool generic = is_generic(f.result);
      for (std::string_view p : params) generic = generic || p.find("gen") != std::string_view::npos;
      for (int size = 1; size <= (generic ? 4 : 1); ++size) {
        Signature s;
        s.where = availability(f.stages, f.v);
        s.result = parse_type(f.result, size);
        for (std::string_view p : params) {
          bool writes = false;
          for (std::string_view q : {"out ", "inout "})
            if (p.substr(0, q.size()) == q) {
              p.remove_prefix(q.size());
              writes = true;
            }
          s.params.push_back(parse_type(p, size));
          s.writes.push_back(writes);
        }
        out.functions[f.name].push_back(std::move(s));
      }
    }
    for (const char* n : kExtensionNames) out.extension_names.insert(n);
    return out;
  }();
  return t;
}

bool plain(const Type& t) { return t.is_basic() && !t.is_array(); }

// 0: the argument is the parameter's type; 1: it converts implicitly; -1: it does not fit.
int fit(const Type& arg, const Type& param, bool writes) {
  if (same_type(arg, param)) return 0;
  if (writes || !plain(arg) || !plain(param) || arg.rows != param.rows || arg.cols != param.cols) return -1;
  return converts_implicitly(arg.base, param.base) ? 1 : -1;
}

}  // namespace

void declare_builtin_variables(const BuiltinTarget& target, const BuiltinVariableSink& sink) {
  for (const RawVariable& v : kVariables) {
    if (!availability(v.stages, v.v).has(target)) continue;
    std::optional<Constant> value;
    if (v.storage == Storage::none) value = Constant{BaseType::int_, {static_cast<double>(v.value)}};
    sink(v.name, parse_type(v.type, 1), v.storage, value);
  }
}

bool is_builtin_variable_name(const std::string& name) { return name.compare(0, 3, "gl_") == 0; }

bool builtin_call_type(const BuiltinTarget& target, const std::string& name, const std::vector<Expr*>& args,
                       Type& result) {
  const Tables& t = tables();
  result = Type{};
  auto it = t.functions.find(name);
  if (it == t.functions.end()) return t.extension_names.count(name) > 0;
  struct Candidate {
    const Signature* s;
    int conversions;
  };
  std::vector<Candidate> fits;
  bool exists = false;
  for (const Signature& s : it->second) {
    if (!s.where.has(target)) continue;
    exists = true;
    if (s.params.size() != args.size()) continue;
    int conversions = 0;
    bool ok = true;
    for (size_t i = 0; i < args.size() && ok; ++i) {
      const Type& a = args[i]->type;
      if (a.is_error()) continue;  // unknown: it may fit
      int f = fit(a, s.params[i], s.writes[i]);
      ok = f >= 0;
      conversions += f > 0;
    }
    if (ok) fits.push_back({&s, conversions});
  }
  if (!exists) return t.extension_names.count(name) > 0;
  if (fits.empty()) return true;
  int best = std::min_element(fits.begin(), fits.end(), [](const Candidate& a, const Candidate& b) {
               return a.conversions < b.conversions;
             })->conversions;
  const Signature* chosen = nullptr;
  for (const Candidate& c : fits) {
    if (c.conversions != best) continue;
    if (!chosen) {
      chosen = c.s;
    } else if (!same_type(chosen->result, c.s->result)) {
      return true;  // ambiguous, with different results: unknown
    }
  }
  result = chosen->result;
  bool unique = std::count_if(fits.begin(), fits.end(), [&](const Candidate& c) { return c.conversions == best; }) == 1;
  if (unique)
    for (size_t i = 0; i < args.size(); ++i)
      if (!args[i]->type.is_error() && fit(args[i]->type, chosen->params[i], false) == 1)
        args[i]->converted_to = chosen->params[i].base;
  return true;
}

bool builtin_writes_argument(const std::string& name, size_t index, size_t arity) {
  auto it = tables().functions.find(name);
  if (it == tables().functions.end()) return false;
  for (const Signature& s : it->second)
    if (s.params.size() == arity && index < arity && s.writes[index]) return true;
  return false;
}

bool builtin_takes_integer(const std::string& name, size_t index, size_t arity) {
  auto it = tables().functions.find(name);
  if (it == tables().functions.end()) return true;  // unknown: assume it may
  for (const Signature& s : it->second)
    if (s.params.size() == arity && index < arity && s.params[index].is_integer()) return true;
  return false;
}

}  // namespace sc::lint
