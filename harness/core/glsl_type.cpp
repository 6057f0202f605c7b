#include "core/glsl_type.h"

#include <cstdio>
#include <cstring>
#include <unordered_map>

namespace sc::glsl {

bool Type::is_basic() const {
  switch (base) {
    case BaseType::bool_: case BaseType::int_: case BaseType::uint_: case BaseType::float_: case BaseType::double_:
      return true;
    default:
      return false;
  }
}

Type Type::element() const {
  Type t = *this;
  if (!t.array.empty()) {
    t.array.erase(t.array.begin());
  } else if (t.cols > 1) {
    t.cols = 1;  // a column
  } else if (t.rows > 1) {
    t.rows = 1;  // a component
  } else {
    t = Type{};
  }
  return t;
}

bool same_type(const Type& a, const Type& b) {
  if (a.base != b.base || a.rows != b.rows || a.cols != b.cols || a.array != b.array) return false;
  if (a.base == BaseType::struct_) return a.fields == b.fields || (a.name == b.name && !a.name.empty());
  if (a.base == BaseType::sampler || a.base == BaseType::image) return a.name == b.name;
  return true;
}

Type scalar_type(BaseType b) {
  Type t;
  t.base = b;
  return t;
}

Type vector_type(BaseType b, int n) {
  Type t = scalar_type(b);
  t.rows = n < 1 ? 1 : n;
  return t;
}

Type matrix_type(BaseType b, int cols, int rows) {
  Type t = scalar_type(b);
  t.cols = cols;
  t.rows = rows;
  return t;
}

Type with_base(const Type& t, BaseType b) {
  Type r = t;
  r.base = b;
  return r;
}

const char* base_name(BaseType b) {
  switch (b) {
    case BaseType::void_: return "void";
    case BaseType::bool_: return "bool";
    case BaseType::int_: return "int";
    case BaseType::uint_: return "uint";
    case BaseType::float_: return "float";
    case BaseType::double_: return "double";
    case BaseType::sampler: return "sampler";
    case BaseType::image: return "image";
    case BaseType::atomic_uint: return "atomic_uint";
    case BaseType::struct_: return "struct";
    case BaseType::error: break;
  }
  return "<error>";
}

std::string type_name(const Type& t) {
  std::string s;
  const char* prefix = "";
  switch (t.base) {
    case BaseType::double_: prefix = "d"; break;
    case BaseType::int_: prefix = "i"; break;
    case BaseType::uint_: prefix = "u"; break;
    case BaseType::bool_: prefix = "b"; break;
    default: break;
  }
  // A struct, sampler or image by its name; a type the front end does not know by its spelling.
  if (t.base == BaseType::struct_ || t.base == BaseType::sampler || t.base == BaseType::image ||
      (t.base == BaseType::error && !t.name.empty()))
    s = t.name;
  else if (t.cols > 1 && t.is_basic())
    s = std::string(prefix) + "mat" + std::to_string(t.cols) + (t.cols == t.rows ? "" : "x" + std::to_string(t.rows));
  else if (t.rows > 1 && t.is_basic()) s = std::string(prefix) + "vec" + std::to_string(t.rows);
  else s = base_name(t.base);
  for (int n : t.array) s += "[" + (n > 0 ? std::to_string(n) : std::string()) + "]";
  return s;
}

namespace {

const char* const kSamplers[] = {
    "sampler1D", "sampler2D", "sampler3D", "samplerCube", "sampler2DRect", "sampler1DArray", "sampler2DArray",
    "samplerCubeArray", "samplerBuffer", "sampler2DMS", "sampler2DMSArray", "sampler1DShadow", "sampler2DShadow",
    "sampler2DRectShadow", "sampler1DArrayShadow", "sampler2DArrayShadow", "samplerCubeShadow",
    "samplerCubeArrayShadow", "samplerExternalOES", "isampler1D", "isampler2D", "isampler3D", "isamplerCube",
    "isampler2DRect", "isampler1DArray", "isampler2DArray", "isamplerCubeArray", "isamplerBuffer", "isampler2DMS",
    "isampler2DMSArray", "usampler1D", "usampler2D", "usampler3D", "usamplerCube", "usampler2DRect",
    "usampler1DArray", "usampler2DArray", "usamplerCubeArray", "usamplerBuffer", "usampler2DMS",
    "usampler2DMSArray"};
const char* const kImages[] = {"image1D", "image2D", "image3D", "imageCube", "image2DRect", "image1DArray",
                               "image2DArray", "imageCubeArray", "imageBuffer", "image2DMS", "image2DMSArray"};

// "vec3" -> 3 after `prefix` + "vec"; 0 when `word` is not such a name.
int vector_size(std::string_view word, const char* prefix) {
  size_t p = std::strlen(prefix);
  if (word.size() != p + 4 || word.compare(0, p, prefix) != 0 || word.compare(p, 3, "vec") != 0) return 0;
  char n = word.back();
  return n >= '2' && n <= '4' ? n - '0' : 0;
}

bool matrix_size(std::string_view word, const char* prefix, int& cols, int& rows) {
  size_t p = std::strlen(prefix);
  if (word.compare(0, p, prefix) != 0 || word.compare(p, 3, "mat") != 0) return false;
  std::string_view rest = word.substr(p + 3);
  auto digit = [](char c) { return c >= '2' && c <= '4'; };
  if (rest.size() == 1 && digit(rest[0])) {
    cols = rows = rest[0] - '0';
    return true;
  }
  if (rest.size() == 3 && digit(rest[0]) && rest[1] == 'x' && digit(rest[2])) {
    cols = rest[0] - '0';
    rows = rest[2] - '0';
    return true;
  }
  return false;
}

// The type of a built-in type word, computed (builtin_type() keeps a table of these).
bool compute_builtin_type(std::string_view w, Type& out) {
  static const std::pair<const char*, BaseType> scalars[] = {
      {"void", BaseType::void_}, {"bool", BaseType::bool_},     {"int", BaseType::int_},
      {"uint", BaseType::uint_}, {"float", BaseType::float_},   {"double", BaseType::double_},
      {"atomic_uint", BaseType::atomic_uint}};
  for (const auto& [name, base] : scalars)
    if (w == name) {
      out = scalar_type(base);
      return true;
    }
  static const std::pair<const char*, BaseType> vectors[] = {
      {"", BaseType::float_}, {"i", BaseType::int_}, {"u", BaseType::uint_}, {"b", BaseType::bool_}, {"d", BaseType::double_}};
  for (const auto& [prefix, base] : vectors)
    if (int n = vector_size(w, prefix)) {
      out = vector_type(base, n);
      return true;
    }
  int cols = 0, rows = 0;
  if (matrix_size(w, "", cols, rows) || matrix_size(w, "d", cols, rows)) {
    out = matrix_type(w[0] == 'd' ? BaseType::double_ : BaseType::float_, cols, rows);
    return true;
  }
  for (const char* s : kSamplers)
    if (w == s) {
      out = scalar_type(BaseType::sampler);
      out.name = s;
      return true;
    }
  for (const char* prefix : {"", "i", "u"})
    for (const char* s : kImages)
      if (w == std::string(prefix) + s) {
        out = scalar_type(BaseType::image);
        out.name = std::string(w);
        return true;
      }
  return false;
}

}  // namespace

bool builtin_type(std::string_view w, Type& out) {
  // Asked for almost every identifier the parser meets: a table, built once.
  static const std::unordered_map<std::string, Type> table = [] {
    std::unordered_map<std::string, Type> m;
    std::vector<std::string> words = {"void", "bool", "int", "uint", "float", "double", "atomic_uint"};
    for (const char* p : {"", "i", "u", "b", "d"})
      for (int n = 2; n <= 4; ++n) words.push_back(std::string(p) + "vec" + std::to_string(n));
    for (const char* p : {"", "d"})
      for (int c = 2; c <= 4; ++c) {
        words.push_back(std::string(p) + "mat" + std::to_string(c));
        for (int r = 2; r <= 4; ++r) words.push_back(std::string(p) + "mat" + std::to_string(c) + "x" + std::to_string(r));
      }
    for (const char* s : kSamplers) words.push_back(s);
    for (const char* p : {"", "i", "u"})
      for (const char* s : kImages) words.push_back(std::string(p) + s);
    for (const std::string& w : words) {
      Type t;
      if (compute_builtin_type(w, t)) m.emplace(w, t);
    }
    return m;
  }();
  if (w.empty() || w.size() > 32) return false;
  auto it = table.find(std::string(w));
  if (it == table.end()) return false;
  out = it->second;
  return true;
}

Type type_from_name(std::string_view name) {
  Type t;
  if (!builtin_type(name, t)) t.name = std::string(name.substr(0, 64));
  return t;
}

const char* gl_enum_type_name(unsigned e) {
  // GL 4.6's uniform types (glcorearb.h); core includes no GL header.
  static const std::pair<unsigned, const char*> kTypes[] = {
      {0x1406, "float"}, {0x8B50, "vec2"}, {0x8B51, "vec3"}, {0x8B52, "vec4"},
      {0x140A, "double"}, {0x8FFC, "dvec2"}, {0x8FFD, "dvec3"}, {0x8FFE, "dvec4"},
      {0x1404, "int"}, {0x8B53, "ivec2"}, {0x8B54, "ivec3"}, {0x8B55, "ivec4"},
      {0x1405, "uint"}, {0x8DC6, "uvec2"}, {0x8DC7, "uvec3"}, {0x8DC8, "uvec4"},
      {0x8B56, "bool"}, {0x8B57, "bvec2"}, {0x8B58, "bvec3"}, {0x8B59, "bvec4"},
      {0x8B5A, "mat2"}, {0x8B5B, "mat3"}, {0x8B5C, "mat4"},
      {0x8B65, "mat2x3"}, {0x8B66, "mat2x4"}, {0x8B67, "mat3x2"}, {0x8B68, "mat3x4"}, {0x8B69, "mat4x2"}, {0x8B6A, "mat4x3"},
      {0x8F46, "dmat2"}, {0x8F47, "dmat3"}, {0x8F48, "dmat4"},
      {0x8F49, "dmat2x3"}, {0x8F4A, "dmat2x4"}, {0x8F4B, "dmat3x2"}, {0x8F4C, "dmat3x4"}, {0x8F4D, "dmat4x2"}, {0x8F4E, "dmat4x3"},
      {0x8B5D, "sampler1D"}, {0x8B5E, "sampler2D"}, {0x8B5F, "sampler3D"}, {0x8B60, "samplerCube"},
      {0x8B61, "sampler1DShadow"}, {0x8B62, "sampler2DShadow"}, {0x8DC0, "sampler1DArray"}, {0x8DC1, "sampler2DArray"},
      {0x8DC3, "sampler1DArrayShadow"}, {0x8DC4, "sampler2DArrayShadow"}, {0x8DC5, "samplerCubeShadow"},
      {0x8B63, "sampler2DRect"}, {0x8B64, "sampler2DRectShadow"}, {0x8DC2, "samplerBuffer"},
      {0x9108, "sampler2DMS"}, {0x910B, "sampler2DMSArray"}, {0x900C, "samplerCubeArray"}, {0x900D, "samplerCubeArrayShadow"},
      {0x8DC9, "isampler1D"}, {0x8DCA, "isampler2D"}, {0x8DCB, "isampler3D"}, {0x8DCC, "isamplerCube"},
      {0x8DCE, "isampler1DArray"}, {0x8DCF, "isampler2DArray"}, {0x8DCD, "isampler2DRect"}, {0x8DD0, "isamplerBuffer"},
      {0x9109, "isampler2DMS"}, {0x910C, "isampler2DMSArray"}, {0x900E, "isamplerCubeArray"},
      {0x8DD1, "usampler1D"}, {0x8DD2, "usampler2D"}, {0x8DD3, "usampler3D"}, {0x8DD4, "usamplerCube"},
      {0x8DD6, "usampler1DArray"}, {0x8DD7, "usampler2DArray"}, {0x8DD5, "usampler2DRect"}, {0x8DD8, "usamplerBuffer"},
      {0x910A, "usampler2DMS"}, {0x910D, "usampler2DMSArray"}, {0x900F, "usamplerCubeArray"}};
  for (const auto& [value, name] : kTypes)
    if (value == e) return name;
  return "";
}

Type type_from_gl_enum(unsigned e) {
  const char* name = gl_enum_type_name(e);
  if (*name) return type_from_name(name);
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", e);
  Type t;
  t.name = std::string("an unsupported type (GL ") + hex + ")";
  return t;
}

bool converts_implicitly(BaseType from, BaseType to) {
  if (from == to) return true;
  switch (to) {
    case BaseType::uint_: return from == BaseType::int_;
    case BaseType::float_: return from == BaseType::int_ || from == BaseType::uint_;
    case BaseType::double_: return from == BaseType::int_ || from == BaseType::uint_ || from == BaseType::float_;
    default: return false;
  }
}

const char* storage_name(Storage s) {
  switch (s) {
    case Storage::in: return "in";
    case Storage::out: return "out";
    case Storage::inout: return "inout";
    case Storage::uniform: return "uniform";
    case Storage::buffer: return "buffer";
    case Storage::shared: return "shared";
    case Storage::attribute: return "attribute";
    case Storage::varying: return "varying";
    case Storage::none: break;
  }
  return "";
}

int StructInfo::field_index(const std::string& f) const {
  for (size_t i = 0; i < fields.size(); ++i)
    if (fields[i].name == f) return static_cast<int>(i);
  return -1;
}

}  // namespace sc::glsl
