// vertex-input-location: the lab's cube feeds positions, normals and texture coordinates at
// the locations render/cube_mesh.h gives (kCubeAttributes) and nothing else. A vertex input
// main() reads from another location reads (0, 0, 0, 1), and a normal at the positions'
// location reads positions; GL says nothing and every case fails without a message. A lab
// rule: it judges a shader against the cube, so it runs where the shader is drawn on it
// (run, grade, lint --cases), not on every file.
#include <cctype>
#include <iterator>
#include <set>
#include <utility>

#include "core/rule_ids.h"
#include "lint/ast_util.h"
#include "lint/cube_inputs.h"
#include "lint/frontend/parser.h"
#include "lint/rules/rules.h"
#include "render/cube_mesh.h"

namespace sc::lint {
namespace {

bool is_upper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool is_lower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Where a new part starts at name[i]: after a lower-case letter (aPos), between letters and
// digits (uv0), and at the last capital of an acronym before a word (UVCoords -> UV Coords;
// not UVs, a plural).
bool starts_part(const std::string& n, size_t i) {
  const char p = n[i - 1], c = n[i];
  if (is_digit(p) != is_digit(c)) return true;
  if (is_lower(p) && is_upper(c)) return true;
  if (!is_upper(p) || !is_upper(c) || i + 1 >= n.size() || !is_lower(n[i + 1])) return false;
  const bool plural = n[i + 1] == 's' && (i + 2 >= n.size() || !is_lower(n[i + 2]));
  return !plural;
}

// Words of attribute names, by the attribute (kCubeAttributes' index) they name.
int attribute_word(const std::string& part) {
  static const std::set<std::string> positions = {"pos", "position", "positions"};
  static const std::set<std::string> normals = {"normal", "normals", "norm", "nrm"};
  static const std::set<std::string> texcoords = {"tex", "texcoord", "texcoords", "texture", "uv", "uvs"};
  if (positions.count(part)) return 0;
  if (normals.count(part)) return 1;
  if (texcoords.count(part)) return 2;
  // Run-together lower-case names (vertexposition, intexcoord): the long words only, so no
  // short one matches inside another word.
  for (const auto& [word, at] : {std::pair<const char*, int>{"position", 0}, {"normal", 1}, {"texcoord", 2}}) {
    std::string w = word;
    if (part.size() > w.size() && (part.compare(part.size() - w.size(), w.size(), w) == 0 ||
                                   (part.back() == 's' && part.compare(part.size() - w.size() - 1, w.size(), w) == 0)))
      return at;
  }
  return -1;
}

// Parts that say nothing of what an input holds: a prefix or stage (in, a, VS_in, varying), a
// space it is in (position_in_view, pos_eye, vertexPosition_modelspace), an index, the "coords"
// of "tex coords".
bool filler_part(const std::string& part) {
  static const std::set<std::string> filler = {
      "a",     "in",     "input",      "out",        "attr",      "attrib",     "attribute",  "varying",
      "vs",    "fs",     "coord",      "coords",     "coordinate", "coordinates", "os",        "ws",
      "ms",    "es",     "view",       "eye",        "world",     "model",      "object",     "local",
      "clip",  "light",  "space",      "modelspace", "worldspace", "viewspace", "eyespace",   "objectspace",
      "clipspace"};
  return filler.count(part) || is_digit(part[0]);
}

// "positions at 0, normals at 1 and texture coordinates at 2", from the table.
std::string fed_list() {
  std::string s;
  const size_t n = std::size(kCubeAttributes);
  for (size_t i = 0; i < n; ++i) {
    s += i == 0 ? "" : i + 1 == n ? " and " : ", ";
    s += std::string(kCubeAttributes[i].what) + " at " + std::to_string(kCubeAttributes[i].location);
  }
  return s;
}

class VertexInputLocation : public Rule {
 public:
  const char* id() const override { return rule_id::kVertexInputLocation; }
  Severity default_severity() const override { return Severity::warning; }
  const char* doc() const override {
    return "--cases: a vertex input read from a location the lab's cube does not feed (positions are at 0, normals "
           "at 1, texture coordinates at 2)";
  }
  const char* help() const override {
    return "The cube's vertex data has positions at attribute location 0, normals at 1 and texture coordinates at "
           "2 (render/cube_mesh.h). An input read from another location gets the default (0, 0, 0, 1) at every "
           "vertex, and a normal declared at location 0 reads positions. Declare layout (location = 0) in vec3 "
           "aPos;, layout (location = 1) in vec3 aNormal; and layout (location = 2) in vec2 aTexCoords;. Checked "
           "where shaders are drawn on the cube (run, grade, lint --cases).";
  }
  bool is_lab_rule() const override { return true; }
  void check_stage(const StageUnit& unit, Findings& out) const override {
    if (unit.stage != Stage::vertex || !unit.ast()) return;
    for (const CubeInputProblem& p : cube_input_problems(*unit.ast()))
      out.add(unit, p.input->loc, p.message, p.input->name);
  }
};

}  // namespace

std::vector<std::string> name_parts(const std::string& name) {
  std::vector<std::string> parts;
  bool open = false;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!std::isalnum(static_cast<unsigned char>(c))) {
      open = false;
      continue;
    }
    if (!open || starts_part(name, i)) parts.emplace_back();
    open = true;
    parts.back() += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return parts;
}

const CubeAttribute* named_cube_attribute(const std::string& name) {
  const std::vector<std::string> parts = name_parts(name);
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    const int at = attribute_word(*it);
    if (at >= 0) return &kCubeAttributes[at];
    if (!filler_part(*it)) return nullptr;  // aTexIndex: an index, whatever it indexes
  }
  return nullptr;
}

std::vector<CubeInputProblem> cube_input_problems(const TranslationUnit& vertex) {
  std::vector<CubeInputProblem> out;
  GlobalUse use = global_use(vertex);
  for (const Symbol* s : vertex.globals) {
    Storage st = s->qualifiers.storage;
    if ((st != Storage::in && st != Storage::attribute) || s->is_block() || !use.read.count(s)) continue;
    const int at = s->qualifiers.location();
    if (at < 0) continue;
    const CubeAttribute* fed = nullptr;
    for (const CubeAttribute& a : kCubeAttributes)
      if (a.location == at) fed = &a;
    const CubeAttribute* named = named_cube_attribute(s->name);
    const std::string use_instead =
        named ? ": use layout (location = " + std::to_string(named->location) + ")" : std::string();
    std::string msg;
    if (!fed)
      msg = "'" + s->name + "' is at location " + std::to_string(at) + ", which the cube does not feed (it feeds " +
            fed_list() + "), so it reads (0, 0, 0, 1) at every vertex" + use_instead;
    else if (named && named != fed)
      msg = "'" + s->name + "' is at location " + std::to_string(at) + ", where the cube feeds " + fed->what + " (" +
            named->what + " are at " + std::to_string(named->location) + ")" + use_instead;
    else
      continue;
    out.push_back({s, msg});
  }
  return out;
}

Diagnostics check_cube_inputs(const std::string& path, const std::string& text) {
  Diagnostics out;
  ParseOptions po;
  po.stage = Stage::vertex;
  std::unique_ptr<SyntaxTree> tree = parse_glsl(text, po);
  if (!tree->complete) return out;
  for (const CubeInputProblem& p : cube_input_problems(tree->unit))
    out.push_back(make_warning(path, p.input->loc.line, p.input->loc.column, rule_id::kVertexInputLocation, p.message));
  return out;
}

std::unique_ptr<Rule> make_vertex_input_location_rule() { return std::make_unique<VertexInputLocation>(); }
}  // namespace sc::lint
