#include "lint/frontend/builtins.h"

#include <cstring>
#include <unordered_map>

namespace sc::lint {
namespace {

Type vec(int n) { return vector_type(BaseType::float_, n); }
Type ivec(int n) { return vector_type(BaseType::int_, n); }
Type mat(int n) { return matrix_type(BaseType::float_, n, n); }
Type arr(Type t, int n) {
  t.array.insert(t.array.begin(), n);
  return t;
}

// How a built-in's result type follows from its arguments.
enum class Rule {
  gen_float,     // float genType: integer arguments become float; the result has the widest argument's shape
  gen_numeric,   // min/max/clamp/abs/sign/mix: integer versions exist, mixed arguments become float
  gen_first,     // the type of the first argument (bitfieldExtract, frexp's x ...)
  scalar,        // length, distance, dot, determinant: a scalar of the arguments' base
  cross,         // vec3
  transpose,     // the transposed matrix
  outer,         // outerProduct(c, r): columns from r, rows from c
  bvec_shape,    // isnan, isinf, lessThan, not ...: a bool of the first argument's shape
  ivec_shape,    // floatBitsToInt, bitCount, findLSB, findMSB
  uvec_shape,    // floatBitsToUint
  vec_shape,     // intBitsToFloat, uintBitsToFloat
  bool_scalar,   // any, all
  texture,       // vec4 / ivec4 / uvec4 by the sampler, float for a shadow lookup
  texture_size,  // int or ivecN by the sampler's dimensions
  fixed,         // the table's type
};

struct Builtin {
  Rule rule;
  Type type;  // Rule::fixed
};

const std::unordered_map<std::string, Builtin>& table() {
  static const std::unordered_map<std::string, Builtin> t = [] {
    std::unordered_map<std::string, Builtin> m;
    for (const char* n :
         {"radians", "degrees", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh",
          "atanh", "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt", "floor", "trunc", "round", "roundEven",
          "ceil", "fract", "mod", "step", "smoothstep", "normalize", "faceforward", "reflect", "refract", "dFdx",
          "dFdy", "fwidth", "dFdxFine", "dFdyFine", "dFdxCoarse", "dFdyCoarse", "fwidthFine", "fwidthCoarse",
          "interpolateAtCentroid", "interpolateAtSample", "interpolateAtOffset", "fma", "modf", "ldexp",
          "matrixCompMult", "inverse"})
      m[n] = {Rule::gen_float, {}};
    for (const char* n : {"min", "max", "clamp", "abs", "sign", "mix"}) m[n] = {Rule::gen_numeric, {}};
    for (const char* n : {"bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "frexp", "uaddCarry",
                          "usubBorrow", "atomicAdd", "atomicMin", "atomicMax", "atomicAnd", "atomicOr",
                          "atomicXor", "atomicExchange", "atomicCompSwap"})
      m[n] = {Rule::gen_first, {}};
    for (const char* n : {"length", "distance", "dot", "determinant"}) m[n] = {Rule::scalar, {}};
    m["cross"] = {Rule::cross, {}};
    m["transpose"] = {Rule::transpose, {}};
    m["outerProduct"] = {Rule::outer, {}};
    for (const char* n : {"isnan", "isinf", "lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual", "equal",
                          "notEqual", "not"})
      m[n] = {Rule::bvec_shape, {}};
    for (const char* n : {"floatBitsToInt", "bitCount", "findLSB", "findMSB"}) m[n] = {Rule::ivec_shape, {}};
    m["floatBitsToUint"] = {Rule::uvec_shape, {}};
    for (const char* n : {"intBitsToFloat", "uintBitsToFloat"}) m[n] = {Rule::vec_shape, {}};
    for (const char* n : {"any", "all"}) m[n] = {Rule::bool_scalar, {}};
    for (const char* n :
         {"texture", "textureProj", "textureLod", "textureOffset", "textureProjOffset", "textureLodOffset",
          "textureProjLod", "textureProjLodOffset", "textureGrad", "textureGradOffset", "textureProjGrad",
          "textureProjGradOffset", "texelFetch", "texelFetchOffset", "textureGather", "textureGatherOffset",
          "textureGatherOffsets", "imageLoad"})
      m[n] = {Rule::texture, {}};
    for (const char* n : {"textureSize", "imageSize"}) m[n] = {Rule::texture_size, {}};
    // The pre-1.30 texture functions, still accepted in compatibility shaders.
    for (const char* n : {"texture1D", "texture2D", "texture3D", "textureCube", "texture1DProj", "texture2DProj",
                          "texture3DProj", "texture1DLod", "texture2DLod", "texture3DLod", "textureCubeLod",
                          "texture1DProjLod", "texture2DProjLod", "texture3DProjLod", "shadow1D", "shadow2D",
                          "shadow1DProj", "shadow2DProj", "shadow1DLod", "shadow2DLod", "texture2DRect", "ftransform"})
      m[n] = {Rule::fixed, vec(4)};
    m["textureQueryLod"] = {Rule::fixed, vec(2)};
    for (const char* n : {"textureQueryLevels", "textureSamples", "imageSamples"})
      m[n] = {Rule::fixed, scalar_type(BaseType::int_)};
    for (const char* n : {"packUnorm2x16", "packSnorm2x16", "packUnorm4x8", "packSnorm4x8", "packHalf2x16",
                          "atomicCounter", "atomicCounterIncrement", "atomicCounterDecrement"})
      m[n] = {Rule::fixed, scalar_type(BaseType::uint_)};
    for (const char* n : {"unpackUnorm2x16", "unpackSnorm2x16", "unpackHalf2x16"}) m[n] = {Rule::fixed, vec(2)};
    for (const char* n : {"unpackUnorm4x8", "unpackSnorm4x8"}) m[n] = {Rule::fixed, vec(4)};
    m["packDouble2x32"] = {Rule::fixed, scalar_type(BaseType::double_)};
    m["unpackDouble2x32"] = {Rule::fixed, vector_type(BaseType::uint_, 2)};
    m["noise1"] = {Rule::fixed, vec(1)};
    m["noise2"] = {Rule::fixed, vec(2)};
    m["noise3"] = {Rule::fixed, vec(3)};
    m["noise4"] = {Rule::fixed, vec(4)};
    for (const char* n : {"EmitVertex", "EndPrimitive", "EmitStreamVertex", "EndStreamPrimitive", "barrier",
                          "memoryBarrier", "memoryBarrierAtomicCounter", "memoryBarrierBuffer",
                          "memoryBarrierShared", "memoryBarrierImage", "groupMemoryBarrier", "imageStore",
                          "umulExtended", "imulExtended"})
      m[n] = {Rule::fixed, scalar_type(BaseType::void_)};
    return m;
  }();
  return t;
}

bool usable(const Expr* e) { return e && e->type.is_basic(); }

// The argument with the most components: step(float, vec3) and max(vec3, float) are vec3.
const Type* widest(const std::vector<Expr*>& args) {
  const Type* best = nullptr;
  for (const Expr* a : args)
    if (usable(a) && (!best || a->type.components() > best->components())) best = &a->type;
  return best;
}

void convert_to(const std::vector<Expr*>& args, BaseType b) {
  for (Expr* a : args)
    if (usable(a) && a->type.base != b && converts_implicitly(a->type.base, b)) a->converted_to = b;
}

Type texture_result(const std::vector<Expr*>& args, const std::string& name) {
  if (args.empty() || args[0]->type.base != BaseType::sampler) {
    if (!args.empty() && args[0]->type.base == BaseType::image) {
      const std::string& s = args[0]->type.name;
      return vector_type(s[0] == 'i' ? BaseType::int_ : s[0] == 'u' ? BaseType::uint_ : BaseType::float_, 4);
    }
    return Type{};
  }
  const std::string& s = args[0]->type.name;
  BaseType b = s[0] == 'i' ? BaseType::int_ : s[0] == 'u' ? BaseType::uint_ : BaseType::float_;
  bool gather = name.compare(0, 13, "textureGather") == 0;
  if (s.find("Shadow") != std::string::npos && !gather) return scalar_type(BaseType::float_);
  return vector_type(b, 4);
}

Type size_result(const std::vector<Expr*>& args) {
  if (args.empty()) return Type{};
  const std::string& s = args[0]->type.name;
  int n = 2;
  if (s.find("1D") != std::string::npos || s.find("Buffer") != std::string::npos) n = 1;
  if (s.find("3D") != std::string::npos || s.find("CubeArray") != std::string::npos ||
      (s.find("Array") != std::string::npos && s.find("1DArray") == std::string::npos))
    n = 3;
  return n == 1 ? scalar_type(BaseType::int_) : ivec(n);
}

}  // namespace

void declare_builtin_variables(Stage stage, const BuiltinVariableSink& sink) {
  const Type f = scalar_type(BaseType::float_), i = scalar_type(BaseType::int_), b = scalar_type(BaseType::bool_);
  const std::optional<Constant> none;
  auto constant = [](int v) { return std::optional<Constant>(Constant{BaseType::int_, {static_cast<double>(v)}}); };
  const std::pair<const char*, int> limits[] = {{"gl_MaxDrawBuffers", 8},          {"gl_MaxClipDistances", 8},
                                                {"gl_MaxTextureUnits", 16},        {"gl_MaxTextureCoords", 8},
                                                {"gl_MaxLights", 8},               {"gl_MaxVertexAttribs", 16},
                                                {"gl_MaxTextureImageUnits", 16},   {"gl_MaxCombinedTextureImageUnits", 80},
                                                {"gl_MaxVertexTextureImageUnits", 16}, {"gl_MaxClipPlanes", 8}};
  for (const auto& [name, v] : limits) sink(name, i, Storage::none, constant(v));
  // Compatibility-profile state, readable in both stages.
  for (const char* m : {"gl_ModelViewMatrix", "gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix",
                        "gl_ModelViewMatrixInverse", "gl_ProjectionMatrixInverse",
                        "gl_ModelViewProjectionMatrixInverse", "gl_ModelViewMatrixTranspose",
                        "gl_ProjectionMatrixTranspose", "gl_ModelViewProjectionMatrixTranspose",
                        "gl_ModelViewMatrixInverseTranspose", "gl_ProjectionMatrixInverseTranspose",
                        "gl_ModelViewProjectionMatrixInverseTranspose"})
    sink(m, mat(4), Storage::uniform, none);
  sink("gl_NormalMatrix", mat(3), Storage::uniform, none);
  sink("gl_TextureMatrix", arr(mat(4), 8), Storage::uniform, none);
  sink("gl_NormalScale", f, Storage::uniform, none);
  if (stage == Stage::vertex) {
    sink("gl_Position", vec(4), Storage::out, none);
    sink("gl_PointSize", f, Storage::out, none);
    sink("gl_ClipDistance", arr(f, 0), Storage::out, none);
    sink("gl_ClipVertex", vec(4), Storage::out, none);
    sink("gl_VertexID", i, Storage::in, none);
    sink("gl_InstanceID", i, Storage::in, none);
    sink("gl_DrawID", i, Storage::in, none);
    sink("gl_BaseVertex", i, Storage::in, none);
    sink("gl_BaseInstance", i, Storage::in, none);
    for (const char* v : {"gl_Vertex", "gl_Color", "gl_SecondaryColor", "gl_MultiTexCoord0", "gl_MultiTexCoord1",
                          "gl_MultiTexCoord2", "gl_MultiTexCoord3", "gl_MultiTexCoord4", "gl_MultiTexCoord5",
                          "gl_MultiTexCoord6", "gl_MultiTexCoord7"})
      sink(v, vec(4), Storage::in, none);
    sink("gl_Normal", vec(3), Storage::in, none);
    sink("gl_FogCoord", f, Storage::in, none);
    for (const char* v : {"gl_FrontColor", "gl_BackColor", "gl_FrontSecondaryColor", "gl_BackSecondaryColor"})
      sink(v, vec(4), Storage::out, none);
    sink("gl_TexCoord", arr(vec(4), 0), Storage::out, none);
    sink("gl_FogFragCoord", f, Storage::out, none);
  } else {
    sink("gl_FragCoord", vec(4), Storage::in, none);
    sink("gl_FrontFacing", b, Storage::in, none);
    sink("gl_PointCoord", vector_type(BaseType::float_, 2), Storage::in, none);
    sink("gl_ClipDistance", arr(f, 0), Storage::in, none);
    sink("gl_PrimitiveID", i, Storage::in, none);
    sink("gl_SampleID", i, Storage::in, none);
    sink("gl_SamplePosition", vector_type(BaseType::float_, 2), Storage::in, none);
    sink("gl_SampleMaskIn", arr(i, 0), Storage::in, none);
    sink("gl_Layer", i, Storage::in, none);
    sink("gl_ViewportIndex", i, Storage::in, none);
    sink("gl_HelperInvocation", b, Storage::in, none);
    sink("gl_FragDepth", f, Storage::out, none);
    sink("gl_SampleMask", arr(i, 0), Storage::out, none);
    sink("gl_FragColor", vec(4), Storage::out, none);
    sink("gl_FragData", arr(vec(4), 8), Storage::out, none);
    sink("gl_Color", vec(4), Storage::in, none);
    sink("gl_SecondaryColor", vec(4), Storage::in, none);
    sink("gl_TexCoord", arr(vec(4), 0), Storage::in, none);
    sink("gl_FogFragCoord", f, Storage::in, none);
  }
}

bool builtin_call_type(const std::string& name, const std::vector<Expr*>& args, Type& result) {
  auto it = table().find(name);
  if (it == table().end()) return false;
  result = Type{};
  const Builtin& b = it->second;
  const Type* first = args.empty() || !usable(args[0]) ? nullptr : &args[0]->type;
  switch (b.rule) {
    case Rule::fixed:
      result = b.type;
      return true;
    case Rule::texture:
      result = texture_result(args, name);
      return true;
    case Rule::texture_size:
      result = size_result(args);
      return true;
    default:
      break;
  }
  if (!first) return true;  // unknown arguments: unknown result
  for (const Expr* a : args)
    if (a->type.is_error()) return true;
  const Type* w = widest(args);
  bool any_double = false, any_float = false;
  for (const Expr* a : args) {
    if (!usable(a)) continue;
    any_double = any_double || a->type.base == BaseType::double_;
    any_float = any_float || a->type.base == BaseType::float_;
  }
  BaseType floating = any_double ? BaseType::double_ : BaseType::float_;
  switch (b.rule) {
    case Rule::gen_float:
      convert_to(args, floating);
      result = with_base(*w, floating);
      if (name == "modf" || name == "ldexp" || name == "frexp") result = with_base(*first, floating);
      if (name == "inverse" || name == "matrixCompMult") result = with_base(*first, floating);
      break;
    case Rule::gen_numeric: {
      if (name == "mix" && args.size() == 3 && args[2]->type.base == BaseType::bool_) {
        result = *first;  // mix(x, y, bvec): a selection
        break;
      }
      bool floats = any_float || any_double;
      BaseType r = floats ? floating : first->base;
      if (floats) convert_to(args, r);
      result = with_base(*w, r);
      break;
    }
    case Rule::gen_first:
      result = *first;
      break;
    case Rule::scalar:
      convert_to(args, floating);
      result = scalar_type(floating);
      break;
    case Rule::cross:
      convert_to(args, floating);
      result = vector_type(floating, 3);
      break;
    case Rule::transpose:
      result = first->is_matrix() ? matrix_type(first->base, first->rows, first->cols) : Type{};
      break;
    case Rule::outer:
      result = args.size() == 2 && usable(args[1]) ? matrix_type(floating, args[1]->type.rows, first->rows) : Type{};
      break;
    case Rule::bvec_shape:
      result = with_base(*first, BaseType::bool_);
      break;
    case Rule::ivec_shape:
      result = with_base(*first, BaseType::int_);
      break;
    case Rule::uvec_shape:
      result = with_base(*first, BaseType::uint_);
      break;
    case Rule::vec_shape:
      result = with_base(*first, BaseType::float_);
      break;
    case Rule::bool_scalar:
      result = scalar_type(BaseType::bool_);
      break;
    default:
      break;
  }
  return true;
}

bool builtin_writes_argument(const std::string& name, size_t index) {
  if (name == "modf" || name == "frexp") return index == 1;
  if (name == "uaddCarry" || name == "usubBorrow") return index == 2;
  if (name == "umulExtended" || name == "imulExtended") return index == 2 || index == 3;
  return false;
}

}  // namespace sc::lint
