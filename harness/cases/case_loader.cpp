#include "cases/case_loader.h"

#include "cases/case_values.h"
#include "cases/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "core/file_walk.h"
#include "core/requirement.h"
#include "core/rule_ids.h"
#include "core/text_util.h"

namespace fs = std::filesystem;

namespace sc {
namespace {

// Collects diagnostics while walking one document; every check reports and goes on.
class Reader : public YamlReader {
 public:
  explicit Reader(std::string file) : YamlReader(file, "case"), dir_(fs::path(file).parent_path()) {}

  bool numbers(const YAML::Node& n, const std::string& key_path, size_t count, double* out) {
    if (!n.IsSequence() || n.size() != count) {
      error(n, key_path, "expected a list of " + std::to_string(count) + " numbers, got " + describe(n),
            rule_id::kCaseType);
      return false;
    }
    bool ok = true;
    for (size_t i = 0; i < count; ++i)
      ok = number(n[i], key_path + "[" + std::to_string(i) + "]", out[i]) && ok;
    return ok;
  }

  bool vec3(const YAML::Node& n, const std::string& key_path, Vec3& out) {
    return numbers(n, key_path, 3, out.data());
  }

  std::string resolve(const std::string& p) const {
    fs::path path(p);
    if (path.is_relative()) path = dir_ / path;
    return path.lexically_normal().string();
  }

  // A path to an existing regular file (shaders); reports missing ones at the value.
  bool existing_file(const YAML::Node& n, const std::string& key_path, std::string& out) {
    if (!n.IsScalar() || n.Scalar().empty()) {
      error(n, key_path, "expected a file path, got " + describe(n), rule_id::kCaseType);
      return false;
    }
    out = resolve(n.Scalar());
    std::error_code ec;
    if (!fs::is_regular_file(out, ec)) {
      error(n, key_path, "file not found: " + out, rule_id::kCaseMissingFile);
      return false;
    }
    return true;
  }

  void shaders(const YAML::Node& n, const std::string& key_path, ShaderPaths& out) {
    if (!check_map(n, key_path, {"vertex", "fragment"})) return;
    for (const char* stage : {"vertex", "fragment"}) {
      YAML::Node s = n[stage];
      if (!s) {
        error(n, key_path, std::string("missing required key '") + stage + "'", rule_id::kCaseMissingKey);
        continue;
      }
      std::string& dst = std::string(stage) == "vertex" ? out.vertex : out.fragment;
      (std::string(stage) == "vertex" ? out.vertex_pos : out.fragment_pos) = pos(s);
      existing_file(s, key_path + "." + stage, dst);
    }
  }

  void transform(const YAML::Node& n, const std::string& key_path, Transform& out) {
    if (!check_map(n, key_path, {"translate", "rotate", "scale"})) return;
    if (n["translate"]) vec3(n["translate"], key_path + ".translate", out.translate);
    if (YAML::Node r = n["rotate"]) {
      if (check_map(r, key_path + ".rotate", {"axis", "degrees"})) {
        if (r["axis"] && vec3(r["axis"], key_path + ".rotate.axis", out.axis)) {
          if (out.axis[0] == 0 && out.axis[1] == 0 && out.axis[2] == 0)
            error(r["axis"], key_path + ".rotate.axis", "the rotation axis must not be zero", rule_id::kCaseValue);
        }
        if (r["degrees"]) number(r["degrees"], key_path + ".rotate.degrees", out.degrees);
      }
    }
    if (YAML::Node s = n["scale"]) {
      double k;
      if (s.IsScalar()) {
        if (number(s, key_path + ".scale", k)) out.scale = {k, k, k};
      } else {
        vec3(s, key_path + ".scale", out.scale);
      }
    }
  }

  // A .png or .exr path, resolved; it need not exist yet (bless writes it).
  bool image_path(const YAML::Node& n, const std::string& key_path, std::string& out) {
    if (!n.IsScalar() || n.Scalar().empty()) {
      error(n, key_path, "expected a file path, got " + describe(n), rule_id::kCaseType);
      return false;
    }
    out = resolve(n.Scalar());
    std::string ext = fs::path(out).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext != ".png" && ext != ".exr") {
      error(n, key_path, "a golden must be a .png or .exr file, got '" + ext + "'", rule_id::kCaseValue);
      return false;
    }
    return true;
  }

  void camera(const YAML::Node& n, const std::string& key_path, Camera& c) {
    if (!check_map(n, key_path, {"position", "target", "up", "fov", "near", "far"})) return;
    if (n["position"]) vec3(n["position"], key_path + ".position", c.position);
    if (n["target"]) vec3(n["target"], key_path + ".target", c.target);
    if (n["up"]) vec3(n["up"], key_path + ".up", c.up);
    if (n["fov"] && number(n["fov"], key_path + ".fov", c.fov) && (c.fov <= 0 || c.fov >= 180))
      error(n["fov"], key_path + ".fov", "must be between 0 and 180 degrees", rule_id::kCaseValue);
    if (n["near"]) number(n["near"], key_path + ".near", c.near_plane);
    if (n["far"]) number(n["far"], key_path + ".far", c.far_plane);
    if (c.near_plane <= 0 || c.far_plane <= c.near_plane)
      error(n, key_path, "needs 0 < near < far", rule_id::kCaseValue);
    if (c.position == c.target) error(n, key_path, "position and target must differ", rule_id::kCaseValue);
  }

  // uniforms: {name: value}. A mapping value nests struct members (material: {ambient: ...});
  // a list of mappings is an array of structs (lights: [{...}, {...}]).
  void uniforms(const YAML::Node& n, const std::string& key_path, const std::string& prefix,
                std::vector<UniformValue>& out) {
    if (!n.IsMap()) {
      error(n, key_path, "expected a mapping of uniform names to values", rule_id::kCaseType);
      return;
    }
    remember_null_values(n);
    for (auto it = n.begin(); it != n.end(); ++it) {
      std::string name = prefix + it->first.Scalar();
      std::string path = key_path + "." + it->first.Scalar();
      // A copy: it->second lives in the iterator's temporary proxy, so a reference would dangle.
      const YAML::Node v = it->second;
      if (!it->first.IsScalar() || it->first.Scalar().empty()) {
        error(it->first, key_path, "a uniform name must be non-empty text", rule_id::kCaseType);
        continue;
      }
      if (v.IsMap() && v.size() == 0) {
        error(v, path, "expected a value or struct members, got an empty mapping", rule_id::kCaseType);
        continue;
      }
      UniformValue special;
      bool special_ok = false;
      if (read_special_value(*this, v, path, name, camera_, dir_.string(), special, special_ok)) {
        if (special_ok) {
          special.name = name;
          special.key_path = path;
          special.pos = pos(v);
          add_uniform(std::move(special), v, out);
        }
        continue;
      }
      if (v.IsMap()) {
        uniforms(v, path, name + ".", out);
      } else if (v.IsSequence() && v.size() > 0 && v[0].IsMap()) {
        for (size_t i = 0; i < v.size(); ++i) {
          std::string idx = "[" + std::to_string(i) + "]";
          uniforms(v[i], path + idx, name + idx + ".", out);
        }
      } else {
        UniformValue u;
        u.name = name;
        u.key_path = path;
        u.pos = pos(v);
        if (uniform_value(v, path, u)) add_uniform(std::move(u), v, out);
      }
    }
  }

  void add_uniform(UniformValue u, const YAML::Node& v, std::vector<UniformValue>& out) {
    auto dup = std::find_if(out.begin(), out.end(), [&](const UniformValue& o) { return o.name == u.name; });
    if (dup != out.end())
      error(v, u.key_path, "uniform '" + u.name + "' is bound twice (first at line " + std::to_string(dup->pos.line) + ")",
            rule_id::kCaseDuplicate);
    else
      out.push_back(std::move(u));
  }

  bool uniform_value(const YAML::Node& v, const std::string& path, UniformValue& u) {
    double x;
    UniformValue::Scalar k;
    if (v.IsScalar()) {
      if (!scalar(v, x, k)) {
        error(v, path, "expected a number, bool or list, got " + describe(v), rule_id::kCaseType);
        return false;
      }
      u.values.push_back(x);
      u.kinds.push_back(k);
      return true;
    }
    if (!v.IsSequence() || v.size() == 0) {
      error(v, path, "expected a number, bool or list, got " + describe(v), rule_id::kCaseType);
      return false;
    }
    u.outer = static_cast<int>(v.size());
    bool ok = true;
    for (size_t i = 0; i < v.size(); ++i) {
      std::string ipath = path + "[" + std::to_string(i) + "]";
      const YAML::Node& e = v[i];
      if (e.IsSequence()) {
        if (i == 0) u.inner = static_cast<int>(e.size());
        if (u.inner == 0 || static_cast<int>(e.size()) != u.inner) {
          error(e, ipath, "every inner list must have the same length (" + std::to_string(u.inner) + ")",
                rule_id::kCaseType);
          ok = false;
          continue;
        }
        for (size_t j = 0; j < e.size(); ++j) {
          if (!scalar(e[j], x, k)) {
            error(e[j], ipath + "[" + std::to_string(j) + "]", "expected a number, got " + describe(e[j]),
                  rule_id::kCaseType);
            ok = false;
            continue;
          }
          u.values.push_back(x);
          u.kinds.push_back(k);
        }
      } else if (u.inner != 0 || !scalar(e, x, k)) {
        error(e, ipath, "expected " + std::string(u.inner ? "a list" : "a number") + ", got " + describe(e),
              rule_id::kCaseType);
        ok = false;
      } else {
        u.values.push_back(x);
        u.kinds.push_back(k);
      }
    }
    return ok;
  }

  void object(const YAML::Node& n, const std::string& key_path, ObjectSpec& o, bool main) {
    static const std::vector<std::string> keys = {"name", "shaders", "model", "uniforms", "aliases"};
    if (!main && !check_map(n, key_path, keys)) return;
    if (!main && n["name"]) o.name = n["name"].Scalar();
    if (YAML::Node s = n["shaders"])
      shaders(s, key_path.empty() ? "shaders" : key_path + ".shaders", o.shaders);
    else
      error(n, key_path.empty() ? "shaders" : key_path, "missing required key 'shaders'", rule_id::kCaseMissingKey);
    if (YAML::Node m = n["model"]) transform(m, key_path.empty() ? "model" : key_path + ".model", o.model);
    o.uniforms_pos = pos(n);
    if (YAML::Node u = n["uniforms"]) {
      o.uniforms_pos = pos(u);
      if (!u.IsNull()) uniforms(u, key_path.empty() ? "uniforms" : key_path + ".uniforms", "", o.uniforms);
      assign_texture_units(*this, o.uniforms);
    }
    if (YAML::Node a = n["aliases"]) aliases(a, key_path.empty() ? "aliases" : key_path + ".aliases", o);
  }

  // aliases: {name: other}: both GLSL uniform names, neither empty nor the same.
  void aliases(const YAML::Node& n, const std::string& key_path, ObjectSpec& o) {
    if (!n.IsMap()) {
      error(n, key_path, "expected a mapping of uniform names (lightPos: light.position), got " + describe(n),
            rule_id::kCaseType);
      return;
    }
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YAML::Node k = it->first;  // copies: yaml-cpp's iterator yields a temporary pair
      const YAML::Node v = it->second;
      if (!k.IsScalar() || k.Scalar().empty() || !v.IsScalar() || v.Scalar().empty() || k.Scalar() == v.Scalar()) {
        error(v, key_path, "an alias maps one uniform name to another, different one", rule_id::kCaseValue);
        continue;
      }
      o.aliases.push_back({k.Scalar(), v.Scalar()});
    }
  }

  void tolerance(const YAML::Node& n, Tolerance& t) {
    auto profiles = tolerance_profile_names();
    auto profile = [&](const YAML::Node& p, const std::string& key_path) {
      if (!p.IsScalar() || !tolerance_profile(p.Scalar(), t)) {
        std::string hint = p.IsScalar() ? closest_match(p.Scalar(), profiles) : "";
        error(p, key_path,
              "unknown tolerance profile " + describe(p) + " (one of exact, strict, default, lenient" +
                  (hint.empty() ? "" : "; did you mean '" + hint + "'?") + ")",
              rule_id::kCaseValue);
      }
    };
    if (n.IsScalar()) {
      profile(n, "tolerance");
      return;
    }
    if (!check_map(n, "tolerance", {"profile", "threshold", "relative", "radius", "max_failing"})) return;
    if (n["profile"]) profile(n["profile"], "tolerance.profile");
    double x;
    if (n["threshold"] && number(n["threshold"], "tolerance.threshold", x)) {
      if (x < 0) error(n["threshold"], "tolerance.threshold", "must not be negative", rule_id::kCaseValue);
      t.threshold = x;
    }
    if (n["relative"] && number(n["relative"], "tolerance.relative", x)) t.relative = x;
    if (n["radius"] && number(n["radius"], "tolerance.radius", x)) {
      if (x < 0 || x > 3 || x != std::floor(x))
        error(n["radius"], "tolerance.radius", "must be 0, 1, 2 or 3", rule_id::kCaseValue);
      t.radius = static_cast<int>(x);
    }
    if (n["max_failing"] && number(n["max_failing"], "tolerance.max_failing", x)) {
      if (x < 0 || x != std::floor(x))
        error(n["max_failing"], "tolerance.max_failing", "must be a whole number >= 0", rule_id::kCaseValue);
      t.max_failing = static_cast<long>(x);
    }
    if (!n["profile"] || n.size() > 1) t.profile = "custom";
  }

  void document(const YAML::Node& root, CaseSpec& c) {
    if (!check_map(root, "", case_top_level_keys())) return;
    c.name = fs::path(file()).stem().string();
    if (YAML::Node n = root["name"]) {
      if (!n.IsScalar() || n.Scalar().empty()) error(n, "name", "expected a non-empty string", rule_id::kCaseType);
      else c.name = n.Scalar();
    }
    if (YAML::Node n = root["description"]) c.description = n.IsScalar() ? n.Scalar() : "";
    if (YAML::Node n = root["size"]) {
      double wh[2];
      if (numbers(n, "size", 2, wh)) {
        if (wh[0] < 1 || wh[1] < 1 || wh[0] > 4096 || wh[1] > 4096 || wh[0] != std::floor(wh[0]) ||
            wh[1] != std::floor(wh[1]))
          error(n, "size", "width and height must be whole numbers from 1 to 4096", rule_id::kCaseValue);
        else {
          c.width = static_cast<int>(wh[0]);
          c.height = static_cast<int>(wh[1]);
        }
      }
    }
    if (YAML::Node n = root["camera"]) camera(n, "camera", c.camera);
    camera_ = c.camera;  // for `position: camera` values
    ObjectSpec main_object;
    main_object.name = "main";
    object(root, "", main_object, true);
    c.objects.push_back(std::move(main_object));
    if (YAML::Node n = root["objects"]) {
      if (!n.IsSequence()) {
        error(n, "objects", "expected a list of objects", rule_id::kCaseType);
      } else {
        for (size_t i = 0; i < n.size(); ++i) {
          ObjectSpec o;
          o.name = "object" + std::to_string(i + 1);
          object(n[i], "objects[" + std::to_string(i) + "]", o, false);
          c.objects.push_back(std::move(o));
        }
      }
    }
    if (YAML::Node n = root["clear"]) {
      if (n.IsSequence() && n.size() == 3) {
        numbers(n, "clear", 3, c.clear.data());
        c.clear[3] = 1;
      } else {
        numbers(n, "clear", 4, c.clear.data());
      }
    }
    if (YAML::Node n = root["golden"]) {
      c.golden_pos = pos(n);
      image_path(n, "golden", c.golden);
    }
    if (YAML::Node n = root["alternates"]) {
      if (!n.IsSequence()) {
        error(n, "alternates", "expected a list of {file, renderer}", rule_id::kCaseType);
      } else {
        for (size_t i = 0; i < n.size(); ++i) {
          std::string key = "alternates[" + std::to_string(i) + "]";
          AlternateGolden alt;
          alt.pos = pos(n[i]);
          if (n[i].IsScalar()) {
            image_path(n[i], key, alt.path);
          } else if (check_map(n[i], key, {"file", "renderer"})) {
            if (n[i]["file"]) image_path(n[i]["file"], key + ".file", alt.path);
            else error(n[i], key, "missing required key 'file'", rule_id::kCaseMissingKey);
            if (n[i]["renderer"]) alt.renderer = n[i]["renderer"].Scalar();
          }
          c.alternates.push_back(std::move(alt));
        }
      }
      if (c.golden.empty()) error(n, "alternates", "alternates need a main 'golden' too", rule_id::kCaseMissingKey);
    }
    if (YAML::Node n = root["tolerance"]) tolerance(n, c.tolerance);
    if (YAML::Node n = root["expect"]) expectation(n, c.expect);
    if (YAML::Node n = root["requires"]) requirements(n, c.required);
  }

  // expect: fail | pass | {verdict: fail, on: "softpipe", reason: "..."}
  void expectation(const YAML::Node& n, Expectation& e) {
    e.pos = pos(n);
    auto verdict = [&](const YAML::Node& v, const std::string& key) {
      if (!v.IsScalar() || (v.Scalar() != "fail" && v.Scalar() != "pass")) {
        error(v, key, "expected 'fail' or 'pass', got " + describe(v), rule_id::kCaseValue);
        return;
      }
      e.fail = v.Scalar() == "fail";
    };
    if (n.IsScalar()) {
      verdict(n, "expect");
      return;
    }
    if (!check_map(n, "expect", {"verdict", "on", "reason"})) return;
    if (n["verdict"]) verdict(n["verdict"], "expect.verdict");
    else error(n, "expect", "missing required key 'verdict'", rule_id::kCaseMissingKey);
    for (const char* key : {"on", "reason"}) {
      YAML::Node v = n[key];
      if (!v) continue;
      if (!v.IsScalar() || v.Scalar().empty()) {
        error(v, std::string("expect.") + key, "expected a non-empty string", rule_id::kCaseType);
        continue;
      }
      (std::string(key) == "on" ? e.on : e.reason) = v.Scalar();
    }
  }

  // requires: [egl, GL_ARB_gpu_shader_fp64, "gl >= 4.0"]
  void requirements(const YAML::Node& n, std::vector<Requirement>& out) {
    std::vector<YAML::Node> items;
    if (n.IsScalar()) items.push_back(n);
    else if (n.IsSequence()) for (size_t i = 0; i < n.size(); ++i) items.push_back(n[i]);
    else {
      error(n, "requires", "expected a list of requirements (backends, GL extensions, 'gl >= X.Y')", rule_id::kCaseType);
      return;
    }
    for (size_t i = 0; i < items.size(); ++i) {
      const YAML::Node& v = items[i];
      const std::string key = n.IsScalar() ? "requires" : "requires[" + std::to_string(i) + "]";
      std::string why;
      if (!v.IsScalar() || !valid_requirement(v.Scalar(), why)) {
        error(v, key, v.IsScalar() ? why : "expected a string", rule_id::kCaseValue);
        continue;
      }
      out.push_back(Requirement{v.Scalar(), pos(v)});
    }
  }

 private:
  fs::path dir_;
  Camera camera_;
};

}  // namespace

bool is_known_config_file(const std::string& path) {
  static const char* const names[] = {"action.yml", "action.yaml", "docker-compose.yml", "docker-compose.yaml",
                                      "compose.yml", "compose.yaml", "mkdocs.yml", "codecov.yml"};
  const std::string n = fs::path(path).filename().string();
  return std::any_of(std::begin(names), std::end(names), [&](const char* k) { return n == k; });
}

bool looks_like_case_text(const std::string& text) {
  static const char* const keys[] = {"shaders", "golden", "objects"};
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) return false;
    for (const char* k : keys)
      if (root[k]) return true;
    return false;
  } catch (const YAML::Exception&) {
  }
  for (const char* k : keys) {
    const std::string key = std::string(k) + ":";
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1))
      if (at == 0 || text[at - 1] == '\n') return true;
  }
  return false;
}

const std::vector<std::string>& case_top_level_keys() {
  static const std::vector<std::string> keys = {"name",    "description", "shaders", "size",   "camera",
                                                "model",   "uniforms",    "aliases", "objects", "clear",  "golden",
                                                "alternates", "tolerance", "expect", "requires"};
  return keys;
}

CaseLoad load_case_text(const std::string& text, const std::string& path) {
  CaseLoad result;
  Reader reader(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    result.diagnostics.push_back(make_error(path, e.mark.line + 1, e.mark.column + 1, rule_id::kCaseYaml,
                                            "invalid YAML: " + e.msg));
    return result;
  } catch (const YAML::Exception& e) {
    result.diagnostics.push_back(make_error(path, 0, 0, rule_id::kCaseYaml, std::string("invalid YAML: ") + e.what()));
    return result;
  }
  if (!root || root.IsNull()) {
    result.diagnostics.push_back(make_error(path, 1, 1, rule_id::kCaseYaml, "the case file is empty"));
    return result;
  }
  CaseSpec spec;
  spec.file = path;
  if (!reader.check_structure(root)) {
    result.diagnostics = std::move(reader.diagnostics);
    return result;
  }
  try {
    reader.document(root, spec);
  } catch (const YAML::Exception& e) {
    // yaml-cpp throws on some malformed nodes (e.g. a key that is itself a list).
    reader.diagnostics.push_back(make_error(path, e.mark.line + 1, e.mark.column + 1, rule_id::kCaseYaml,
                                            std::string("invalid case file: ") + e.msg));
  }
  result.diagnostics = std::move(reader.diagnostics);
  if (!has_errors(result.diagnostics)) result.spec = std::move(spec);
  return result;
}

CaseLoad load_case_file(const std::string& path) {
  std::string text, why;
  if (!read_text_file(path, text, &why)) {
    CaseLoad r;
    r.diagnostics.push_back(make_error(path, 0, 0, rule_id::kCaseMissingFile, "cannot read case file: " + why));
    return r;
  }
  return load_case_text(text, path);
}

std::vector<std::string> find_case_files(const std::vector<std::string>& paths, Diagnostics& diagnostics) {
  std::vector<std::string> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found = walk_files(p, [](const std::string& f) {
        std::string ext = fs::path(f).extension().string();
        return (ext == ".yaml" || ext == ".yml") && !is_known_config_file(f);
      });
      if (found.empty())
        diagnostics.push_back(make_warning(p, 0, 0, rule_id::kNoCases, "no *.yaml case files in this folder"));
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      files.push_back(p);
    } else {
      diagnostics.push_back(make_error(p, 0, 0, rule_id::kCaseMissingFile, "no such file or folder"));
    }
  }
  return files;
}

}  // namespace sc
