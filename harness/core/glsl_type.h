// GLSL types, qualifiers and constant values: the one model of GLSL types, used by
// the linter's front end (what a declaration or an expression has), by the uniform
// binder (what a case value must fit) and by the renderer (which glUniform call).
// A type nobody can tell (an undeclared name, a bad operand, a GL type we do not
// model) is BaseType::error, which every rule treats as "unknown": no finding
// rests on it, and no case value fits it.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sc::glsl {

// A 1-based position in the text the front end parsed (the #include-expanded shader).
struct Loc {
  int line = 0;
  int column = 0;
};

enum class BaseType : unsigned char { error, void_, bool_, int_, uint_, float_, double_, sampler, image, atomic_uint, struct_ };

struct StructInfo;

struct Type {
  BaseType base = BaseType::error;
  int rows = 1;                        // components of a vector, rows of a matrix; 1 for a scalar
  int cols = 1;                        // columns of a matrix; 1 otherwise
  std::string name;                    // sampler, image and struct types: "sampler2DShadow", "Light"
  const StructInfo* fields = nullptr;  // struct_ (and interface blocks): the members
  std::vector<int> array;              // array sizes, outermost first; 0 = unsized or unknown

  bool is_error() const { return base == BaseType::error; }
  bool is_array() const { return !array.empty(); }
  bool is_scalar() const { return !is_array() && rows == 1 && cols == 1 && is_basic(); }
  bool is_vector() const { return !is_array() && rows > 1 && cols == 1 && is_basic(); }
  bool is_matrix() const { return !is_array() && cols > 1 && is_basic(); }
  bool is_basic() const;     // bool, int, uint, float or double (scalar, vector or matrix)
  bool is_floating() const { return base == BaseType::float_ || base == BaseType::double_; }
  bool is_integer() const { return base == BaseType::int_ || base == BaseType::uint_; }
  bool is_numeric() const { return is_floating() || is_integer(); }
  int components() const { return rows * cols; }

  Type element() const;      // an array's element type, a matrix's column, a vector's component
};

bool same_type(const Type& a, const Type& b);

Type scalar_type(BaseType b);
Type vector_type(BaseType b, int n);        // n == 1 gives the scalar
Type matrix_type(BaseType b, int cols, int rows);
Type with_base(const Type& t, BaseType b);  // same shape, another component type

// GLSL spelling: "vec3", "ivec2", "mat4", "mat2x3" (columns x rows), "float[3]", "Light".
std::string type_name(const Type& t);
const char* base_name(BaseType b);          // "float", "int", ... (error: "<error>")

// Built-in type words: "float", "vec3", "mat3x4", "sampler2D", "void" ... -> the type.
bool builtin_type(std::string_view word, Type& out);
// The same for a name GL reflection gives ("vec3", "sampler2D"); a name that is not a
// built-in type gives BaseType::error with the name kept (for messages).
Type type_from_name(std::string_view name);
// The GLSL spelling of a GL type enum as GL and glslang reflection report a uniform's type
// (0x8B51 -> "vec3", 0x8B65 -> "mat2x3"), or "" for one that is not a GLSL type. The one
// table: the renderer (GL's active uniforms) and the linter (glslang's) both read it.
const char* gl_enum_type_name(unsigned gl_enum);
// The type of such an enum; one not in the table gives BaseType::error named
// "an unsupported type (GL 0x9051)", for messages.
Type type_from_gl_enum(unsigned gl_enum);

// Whether a value of `from` converts implicitly to `to` (int -> uint -> float -> double).
bool converts_implicitly(BaseType from, BaseType to);

enum class Storage : unsigned char { none, in, out, inout, uniform, buffer, shared, attribute, varying };
enum class Interpolation : unsigned char { none, smooth, flat, noperspective };

// One layout qualifier id, with its value when it has one: layout(location = BASE + 2) is
// {"location", 2} when BASE is a constant the front end folds. Ids are case-insensitive in
// GLSL and kept in lower case (`Location = 2` is "location").
struct LayoutQualifier {
  std::string id;
  bool has_value = false;  // written with `= expression`
  bool known = false;      // ... and that expression folded to an integer `value`
  long long value = 0;
  Loc loc;                 // of the id
};

struct Qualifiers {
  Storage storage = Storage::none;
  Interpolation interpolation = Interpolation::none;
  bool constant = false;                 // const
  bool centroid = false, sample = false, patch = false, invariant = false, precise = false;
  std::vector<LayoutQualifier> layout;   // in order; a later id overrides an earlier one
  std::vector<std::string> words;        // every qualifier in order, "layout(location=0)" whole
  Loc loc;                               // of the first qualifier

  // The last layout qualifier `id` (lower case), or null.
  const LayoutQualifier* layout_id(std::string_view id) const {
    const LayoutQualifier* found = nullptr;
    for (const LayoutQualifier& l : layout)
      if (l.id == id) found = &l;
    return found;
  }
  // layout(location = N) when N is known, else -1.
  int location() const {
    const LayoutQualifier* l = layout_id("location");
    return l && l->known && l->value >= 0 && l->value < (1 << 30) ? static_cast<int>(l->value) : -1;
  }
};

const char* storage_name(Storage s);     // "in", "uniform", ... ("" for none)

// A member of a struct or an interface block.
struct Field {
  std::string name;
  Type type;
  Qualifiers qualifiers;  // interpolation of an interface block's member
  Loc loc;
};

struct StructInfo {
  std::string name;       // the struct or block name ("" for an anonymous struct)
  std::vector<Field> fields;
  bool is_block = false;  // an interface block (uniform Matrices { ... }, out VS_OUT { ... })
  Loc loc;

  int field_index(const std::string& field) const;  // -1 when there is none
};

// A folded constant: components in column-major order, as doubles (so 1/2 is folded
// with integer semantics first, then stored as 0.0; 1.0/0.0 is +inf).
struct Constant {
  BaseType base = BaseType::error;  // bool_, int_, uint_, float_ or double_
  std::vector<double> v;
};

}  // namespace sc::glsl
