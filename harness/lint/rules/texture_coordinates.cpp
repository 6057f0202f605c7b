// texture-coordinates: a 2D texture lookup (texture(), texture2D() ... on a sampler2D) at
// coordinates the vertex shader does not pass on: a fragment input it declares but never
// writes (every fragment then reads one undefined value; zero on llvmpipe, so the whole
// object takes the colour of one texel), or one it writes only from positions or normals
// (aPos.xy) instead of the cube's texture coordinates (aTexCoords at location 2). Cube maps,
// 3D textures, shadow maps and projective lookups take directions or positions by design,
// so only 2D coordinate lookups are judged.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/cube_inputs.h"
#include "lint/rules/rules.h"
#include "render/cube_mesh.h"

namespace sc::lint {
namespace {

bool is_global(const Symbol* s) { return s && s->kind == SymbolKind::global; }
bool is_fragment_input(const Symbol& s) {
  return s.qualifiers.storage == Storage::in || s.qualifiers.storage == Storage::varying;
}
// GLSL 1.20's `attribute` is a vertex input too (its `varying` is an output).
bool is_vertex_input(const Symbol& s) {
  return !s.is_block() && (s.qualifiers.storage == Storage::in || s.qualifiers.storage == Storage::attribute);
}

// The calls that sample a 2D texture at normalized 2D coordinates. A samplerCube takes a
// direction, a sampler3D a position, a shadow sampler a light-space position with its depth,
// textureProj a homogeneous one: all of them are written from positions on purpose.
bool is_2d_lookup(const Expr& e) {
  static const std::set<std::string> any_sampler = {"texture", "textureLod", "textureOffset", "textureGrad"};
  static const std::set<std::string> only_2d = {"texture2D", "texture2DLod"};
  if (e.kind != ExprKind::call || e.call != CallKind::builtin || e.args.size() < 2) return false;
  if (only_2d.count(e.text)) return true;
  if (!any_sampler.count(e.text)) return false;
  const std::string& sampler = e.args[0]->type.name;
  return sampler == "sampler2D" || sampler == "isampler2D" || sampler == "usampler2D";
}

// A fragment input a lookup reads its coordinates from, and the vertex output that feeds it:
// a variable (TexCoords) or a member of a named interface block (fs_in.uv from vs_out.uv).
struct Varying {
  const Symbol* fs = nullptr;  // the input variable or block instance
  std::string member;          // "" for a variable
  std::string fs_name, vs_name;
  const Symbol* vs = nullptr;  // the output variable or block
  Loc vs_loc;                  // the output's declaration (the member's, in a block)
  Type type;                   // as the fragment shader declares it
};

// The fragment input `e` reads (TexCoords, fs_in.uv), with its name; null for anything else.
const Symbol* input_of(const Expr& e, std::string& member) {
  if (e.kind == ExprKind::name && is_global(e.symbol) && !e.symbol->is_block() && is_fragment_input(*e.symbol)) {
    member.clear();
    return e.symbol;
  }
  if (e.kind == ExprKind::member && e.args.size() == 1 && e.args[0]->kind == ExprKind::name) {
    const Symbol* b = e.args[0]->symbol;
    if (is_global(b) && b->is_block() && b->qualifiers.storage == Storage::in) {
      member = e.text;
      return b;
    }
  }
  return nullptr;
}

// The fragment inputs a coordinate expression is made of: TexCoords in TexCoords * 2.0 or
// fract(TexCoords), not in a user function's arguments (its result could be anything) nor in
// another lookup's (that lookup is judged itself) nor in a ternary's condition.
void coordinate_inputs(const Expr* e, std::vector<std::pair<const Symbol*, std::string>>& out) {
  if (!e) return;
  std::string member;
  if (const Symbol* s = input_of(*e, member)) {
    for (const auto& o : out)
      if (o.first == s && o.second == member) return;
    out.push_back({s, member});
    return;
  }
  const bool lookup = !e->args.empty() && e->args[0]->type.base == BaseType::sampler;
  if (e->kind == ExprKind::call && e->call != CallKind::constructor && (e->call != CallKind::builtin || lookup)) return;
  for (size_t i = e->kind == ExprKind::ternary ? 1 : 0; i < e->args.size(); ++i) coordinate_inputs(e->args[i], out);
}

// The vertex shader's side of a fragment input: false when it declares no such output
// (interface-input-not-written says so).
bool find_output(const TranslationUnit& v, const Symbol* in, const std::string& member, Varying& x) {
  x.fs = in;
  x.member = member;
  if (member.empty()) {
    x.vs = find_global(v, in->name, {Storage::out, Storage::varying});
    if (!x.vs) return false;
    x.fs_name = x.vs_name = in->name;
    x.vs_loc = x.vs->loc;
    x.type = in->type;
    return true;
  }
  x.vs = find_block(v, in->type.name, {Storage::out});
  if (!x.vs || !x.vs->type.fields || !in->type.fields) return false;
  for (const Field& f : in->type.fields->fields)
    if (f.name == member) x.type = f.type;
  for (const Field& f : x.vs->type.fields->fields)
    if (f.name == member) {
      x.fs_name = in->name + "." + member;
      x.vs_name = x.vs->name.empty() ? member : x.vs->name + "." + member;
      x.vs_loc = f.loc;
      return true;
    }
  return false;
}

// True when the l-value `e` is (part of) the varying's vertex output: UV, UV.x, vs_out.uv.
bool is_output(const Expr* e, const Varying& x) {
  if (x.member.empty()) return base_symbol(e) == x.vs;
  while (e && (e->kind == ExprKind::swizzle || e->kind == ExprKind::index) && !e->args.empty()) e = e->args[0];
  if (!e) return false;
  if (e->kind == ExprKind::member)
    return e->text == x.member && !e->args.empty() && e->args[0]->kind == ExprKind::name && e->args[0]->symbol == x.vs;
  // A member of an anonymous output block is named alone.
  return e->kind == ExprKind::name && e->symbol && e->symbol->kind == SymbolKind::block_member &&
         e->symbol->block == x.vs && e->symbol->name == x.member;
}

// True when a function main() reaches writes the output: an assignment, ++/--, an out argument.
bool output_written(const TranslationUnit& v, const Varying& x) {
  bool written = false;
  for (const FunctionDecl* fn : reachable_functions(v))
    walk_exprs(fn->body, [&](const Expr& e, const std::vector<const Expr*>&) {
      if ((e.kind == ExprKind::assign || ((e.kind == ExprKind::unary || e.kind == ExprKind::postfix) &&
                                          is_increment(e.op))) && !e.args.empty() && is_output(e.args[0], x))
        written = true;
      if (e.kind == ExprKind::call) {
        const std::vector<bool> w = written_arguments(v, e);
        for (size_t i = 0; i < w.size() && i < e.args.size(); ++i)
          written = written || (w[i] && is_output(e.args[i], x));
      }
      return !written;
    });
  return written;
}

// The vertex inputs the output's assignments read, in source order, each once.
std::vector<const Symbol*> output_sources(const TranslationUnit& v, const Varying& x) {
  std::vector<const Symbol*> sources;
  walk_exprs(v, [&](const Expr& a, const std::vector<const Expr*>&) {
    if (a.kind != ExprKind::assign || a.args.size() != 2 || !is_output(a.args[0], x)) return true;
    walk_exprs(a.args[1], [&](const Expr& n, const std::vector<const Expr*>&) {
      const Symbol* s = n.kind == ExprKind::name ? n.symbol : nullptr;
      if (is_global(s) && is_vertex_input(*s) && std::find(sources.begin(), sources.end(), s) == sources.end())
        sources.push_back(s);
      return true;
    });
    return true;
  });
  return sources;
}

// The cube attribute a vertex input holds: its location's, else its name's.
const CubeAttribute* cube_attribute(const Symbol& in) {
  const int at = in.qualifiers.location();
  for (const CubeAttribute& c : kCubeAttributes)
    if (c.location == at) return &c;
  return named_cube_attribute(in.name);
}

// True when the fragment shader reads the input other than as a 2D lookup's coordinates
// (FragPos for lighting too): then it cannot simply become the texture coordinates.
bool read_for_more(const TranslationUnit& f, const Varying& x) {
  size_t all = 0, in_lookups = 0;
  auto count = [&](const Expr* root, size_t& n) {
    walk_exprs(root, [&](const Expr& e, const std::vector<const Expr*>&) {
      std::string member;
      if (input_of(e, member) == x.fs && member == x.member) ++n;
      return true;
    });
  };
  walk_exprs(f, [&](const Expr& e, const std::vector<const Expr*>&) {
    std::string member;
    if (input_of(e, member) == x.fs && member == x.member) ++all;
    if (is_2d_lookup(e)) count(e.args[1], in_lookups);
    return true;
  });
  return all > in_lookups;
}

// "'aPos' (positions) and 'aNormal' (normals)": every source, in source order, so the message
// does not depend on which one a set of pointers happens to put first.
std::string source_list(const std::vector<const Symbol*>& sources) {
  std::string s;
  for (size_t i = 0; i < sources.size(); ++i) {
    s += i == 0 ? "" : i + 1 == sources.size() ? " and " : ", ";
    s += "'" + sources[i]->name + "' (" + cube_attribute(*sources[i])->what + ")";
  }
  return s;
}

// What to do instead. An input that is not a vec2, or that the fragment shader reads for
// more than coordinates (FragPos for lighting), cannot become the texture coordinates
// (FragPos = aTexCoords is a type error, or breaks the lighting): pass them in one of their own.
std::string advice(const TranslationUnit& f, const Varying& x, bool written) {
  const bool vec2 = x.type.is_vector() && x.type.rows == 2 && x.type.is_floating();
  const bool more = read_for_more(f, x);
  if (vec2 && !more)
    return written ? "read layout (location = 2) in vec2 aTexCoords and write " + x.vs_name + " = aTexCoords"
                   : "write " + x.vs_name + " = aTexCoords in the vertex shader's main()";
  const std::string how = "(read layout (location = 2) in vec2 aTexCoords, declare out vec2 TexCoords, write "
                          "TexCoords = aTexCoords and sample at TexCoords)";
  const std::string for_more = "is read for more than texture coordinates";
  std::string s = "'" + x.fs_name + "' " +
                  (vec2 ? for_more : "is a " + type_name(x.type) + (more ? " that " + for_more : "")) + ": ";
  if (!written) s += "write it in the vertex shader's main(), and ";
  if (!more) return s + "pass the cube's texture coordinates on in a vec2 instead " + how;
  return s + (written ? "keep it, and " : "") + "pass the cube's texture coordinates on in a vec2 of their own " + how;
}

// For coordinates written from one input that its name calls texture coordinates but whose
// location the cube feeds with something else (layout (location = 1) in vec2 aTexCoord), the
// declaration is the mistake: moving it fixes every use, whatever the output is used for.
std::string source_advice(const TranslationUnit& f, const Varying& x, const std::vector<const Symbol*>& sources) {
  if (sources.size() != 1 || named_cube_attribute(sources.front()->name) != &kCubeAttributes[2])
    return advice(f, x, true);
  const Symbol& s = *sources.front();
  return "'" + s.name + "' is at location " + std::to_string(s.qualifiers.location()) + ", where the cube feeds " +
         cube_attribute(s)->what + ": declare it at layout (location = 2)";
}

class TextureCoordinates : public Rule {
 public:
  const char* id() const override { return rule_id::kTextureCoordinates; }
  // Judged against the cube's attributes (its texture coordinates at location 2): only where
  // the pair is drawn on it (run, grade, lint with cases), like vertex-input-location.
  bool is_lab_rule() const override { return true; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override {
    return "--cases: texture() at coordinates the vertex shader never writes, or writes from positions or normals instead of the cube's aTexCoords";
  }
  const char* help() const override {
    return "The cube feeds texture coordinates at location 2 (layout (location = 2) in vec2 aTexCoords). The vertex "
           "shader must pass them on (TexCoords = aTexCoords) and the fragment shader sample at them "
           "(texture(material.diffuse, TexCoords)). An output never written reads as one value everywhere; one "
           "written from aPos or aNormal stretches the texture over the wrong axes. Cube maps, 3D textures, shadow "
           "maps and textureProj() take directions or positions and are not judged.";
  }
  bool is_pair_rule() const override { return true; }
  void check_pair(const StageUnit& vs, const StageUnit& fs, Findings& out) const override {
    const TranslationUnit &v = *vs.ast(), &f = *fs.ast();
    std::set<std::string> reported;
    walk_exprs(f, [&](const Expr& e, const std::vector<const Expr*>&) {
      if (!is_2d_lookup(e)) return true;
      std::vector<std::pair<const Symbol*, std::string>> inputs;
      coordinate_inputs(e.args[1], inputs);
      for (const auto& [in, member] : inputs) {
        Varying x;
        if (!find_output(v, in, member, x) || reported.count(x.fs_name)) continue;
        if (!output_written(v, x)) {
          report(vs, fs, e, x, "which the vertex shader declares but never writes: every fragment reads the same "
                               "undefined coordinates (one texel everywhere); " + advice(f, x, false), reported, out);
        } else if (inputs.size() == 1) {
          judge_sources(vs, fs, e, x, reported, out);  // of one input alone: TexCoords + Offset is not judged
        }
      }
      return true;
    });
  }

 private:
  // Reports coordinates written only from positions and normals.
  void judge_sources(const StageUnit& vs, const StageUnit& fs, const Expr& call, const Varying& x,
                     std::set<std::string>& reported, Findings& out) const {
    const std::vector<const Symbol*> sources = output_sources(*vs.ast(), x);
    if (sources.empty()) return;
    for (const Symbol* s : sources) {
      const CubeAttribute* c = cube_attribute(*s);
      if (!c || c == &kCubeAttributes[2]) return;  // from the texture coordinates (or something we cannot tell)
    }
    report(vs, fs, call, x, "which the vertex shader writes from " + source_list(sources) +
                                ", not from the cube's texture coordinates: " + source_advice(*fs.ast(), x, sources),
           reported, out);
  }

  void report(const StageUnit& vs, const StageUnit& fs, const Expr& call, const Varying& x, const std::string& what,
              std::set<std::string>& reported, Findings& out) const {
    reported.insert(x.fs_name);
    out.add(fs, call.loc, call.text + "() samples at '" + x.fs_name + "', " + what, x.fs_name);
    out.note(vs, x.vs_loc, "vertex output '" + x.vs_name + "' is declared here");
  }
};

}  // namespace
std::unique_ptr<Rule> make_texture_coordinates_rule() { return std::make_unique<TextureCoordinates>(); }
}  // namespace sc::lint
