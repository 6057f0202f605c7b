// What a case's uniform values bind in a linked program, before anything is set: the
// one reading of names, array elements, declared array sizes, aliases and the
// uniforms shadercheck fills itself. GL-free plain data: bind_uniforms (run) makes
// its settings and diagnostics from it, and lint's case-* rules report from it, so
// `lint --cases` and `run` agree on every value.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "cases/case_spec.h"
#include "render/renderer.h"
#include "render/uniform_binder.h"

namespace sc {

// What one case value does.
struct ValueBinding {
  enum class Kind : unsigned char {
    unused,        // binds no active uniform (misspelt, or dropped by the compiler)
    sets,          // sets `uniform` (at `element`)
    misfit,        // names `uniform` but does not fit its type: `why` (value_fit_error's)
    out_of_range,  // an index past the array's size: `why`
  };
  Kind kind = Kind::unused;
  int uniform = -1;    // index into the active uniforms (sets, misfit, and out_of_range by GL's count)
  int element = -1;    // the array element it sets or names; -1: the whole uniform (every element)
  bool alias = false;  // sets: through `aliases:`, the uniform having the other name
  std::string why;
};

// What one active uniform gets.
struct UniformBinding {
  enum class Kind : unsigned char {
    set,           // from the case's values (a value that did not fit counts: its error says it)
    builtin,       // shadercheck's own value (is_builtin_uniform)
    unbound,       // nothing: it stays zero
    no_texture,    // a sampler the case gives no texture
    not_settable,  // a type a case cannot set (case_settable): left to GL
  };
  Kind kind = Kind::unbound;
  std::string name;                 // for messages: an array's base name ("weights"), else GL's
  std::vector<int> unset_elements;  // set: the elements of an array no value reaches (they stay zero)
  int value = -1;                   // set through `aliases:`: the value it takes
};

struct BindingPlan {
  std::vector<ValueBinding> values;      // one per case value, in order
  std::vector<UniformBinding> uniforms;  // one per active uniform, in order
};

using UniformAliases = std::vector<std::pair<std::string, std::string>>;

// `aliases` (a case's `aliases:`) are pairs of names for one thing: an active uniform named
// like one side that no value reaches takes the other side's value, if it fits. `arrays` are
// the declared sizes (render/uniform_arrays.h): an index past one is out of range, an index
// inside it that GL does not report is an element the program does not read (unused).
BindingPlan plan_bindings(const std::vector<ActiveUniform>& active, const std::vector<UniformValue>& values,
                          const UniformAliases& aliases = {}, const DeclaredArrays& arrays = {});

// The type shadercheck fills a uniform of this name with when the case does not: "mat4"
// for model, view and projection, "vec3" for viewPos; "" for other names.
const char* builtin_uniform_type(const std::string& name);
// Whether shadercheck fills `a`: a built-in name of that type, not an array (a `vec4 viewPos`
// or `mat3 model` is the shader's own: it stays zero).
bool is_builtin_uniform(const ActiveUniform& a);

// The names a value's "did you mean" is chosen from: arrays by their base name.
std::vector<std::string> uniform_hint_names(const std::vector<ActiveUniform>& active);

// "weights[0]" (GL's name of an array) -> "weights"; other names unchanged.
std::string array_base_name(const ActiveUniform& a);

}  // namespace sc
