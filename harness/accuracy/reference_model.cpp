#include "accuracy/reference_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace sc {
namespace {

using D3 = std::array<double, 3>;

D3 add(D3 a, D3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
D3 sub(D3 a, D3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
D3 mul(D3 a, D3 b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
D3 scale(double s, D3 a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(D3 a, D3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 normalize(D3 a) {
  double l = std::sqrt(dot(a, a));
  return l > 0 ? scale(1.0 / l, a) : a;
}
// GLSL reflect(I, N) = I - 2 dot(N, I) N.
D3 reflect(D3 i, D3 n) { return sub(i, scale(2.0 * dot(n, i), n)); }

// A vec3 (or float, first component) uniform of the object, zero when unbound,
// as the uniform binder leaves it.
D3 vec3_of(const ObjectSpec& o, const std::string& name) {
  for (const UniformValue& u : o.uniforms)
    if (u.name == name && u.values.size() >= 3) return {u.values[0], u.values[1], u.values[2]};
  return {0, 0, 0};
}
double float_of(const ObjectSpec& o, const std::string& name) {
  for (const UniformValue& u : o.uniforms)
    if (u.name == name && !u.values.empty()) return u.values[0];
  return 0;
}
bool has(const ObjectSpec& o, const std::string& name) {
  for (const UniformValue& u : o.uniforms)
    if (u.name == name) return true;
  return false;
}
D3 view_pos(const ObjectSpec& o, const Camera& c) {
  return has(o, "viewPos") ? vec3_of(o, "viewPos") : D3{c.position[0], c.position[1], c.position[2]};
}

// pow as GLSL defines it for the base the shaders give (>= 0 after max()).
double spec_pow(double base, double e) { return std::pow(base, e); }

}  // namespace

const char* lighting_model_name(LightingModel m) {
  switch (m) {
    case LightingModel::flat_colour: return "lighting_scene (lightColor * objectColor)";
    case LightingModel::lamp: return "lamp (white)";
    case LightingModel::basic_lighting: return "basic_lighting (ambient 0.1 + diffuse)";
    case LightingModel::specular: return "specular (Phong, strength 0.5, shininess 32)";
    case LightingModel::materials: return "materials (Phong with Material and Light structs)";
  }
  return "?";
}

std::optional<LightingModel> lighting_model_of(const ShaderPaths& shaders, std::string& why) {
  namespace fs = std::filesystem;
  const std::string frag = fs::path(shaders.fragment).filename().string();
  const std::string vert = fs::path(shaders.vertex).filename().string();
  // Vertex shaders that pass world-space FragPos and the normal-matrix Normal.
  const bool lit_vertex = vert == "basic_lighting.vert" || vert == "specular.vert" || vert == "materials.vert";
  const bool position_vertex = vert == "lighting_scene.vert" || vert == "lamp.vert";
  std::optional<LightingModel> m;
  bool vertex_ok = false;
  if (frag == "lighting_scene.frag") m = LightingModel::flat_colour, vertex_ok = position_vertex;
  else if (frag == "lamp.frag") m = LightingModel::lamp, vertex_ok = position_vertex;
  else if (frag == "basic_lighting.frag") m = LightingModel::basic_lighting, vertex_ok = lit_vertex;
  else if (frag == "specular.frag") m = LightingModel::specular, vertex_ok = lit_vertex;
  else if (frag == "materials.frag") m = LightingModel::materials, vertex_ok = lit_vertex;
  if (!m) {
    why = "no reference model for fragment shader '" + frag + "'";
    return std::nullopt;
  }
  if (!vertex_ok) {
    why = "no reference model for '" + frag + "' with vertex shader '" + vert + "'";
    return std::nullopt;
  }
  return m;
}

std::array<double, 3> shade(LightingModel m, const ObjectSpec& o, const Camera& camera, const SurfacePoint& p) {
  const D3 frag_pos = p.position;
  switch (m) {
    case LightingModel::lamp: return {1, 1, 1};
    case LightingModel::flat_colour: return mul(vec3_of(o, "lightColor"), vec3_of(o, "objectColor"));
    case LightingModel::basic_lighting:
    case LightingModel::specular: {
      const D3 light_color = vec3_of(o, "lightColor");
      const D3 ambient = scale(0.1, light_color);
      const D3 norm = normalize(p.normal);
      const D3 light_dir = normalize(sub(vec3_of(o, "lightPos"), frag_pos));
      const double diff = std::max(dot(norm, light_dir), 0.0);
      D3 result = add(ambient, scale(diff, light_color));
      if (m == LightingModel::specular) {
        const D3 view_dir = normalize(sub(view_pos(o, camera), frag_pos));
        const D3 reflect_dir = reflect(scale(-1, light_dir), norm);
        const double spec = spec_pow(std::max(dot(view_dir, reflect_dir), 0.0), 32.0);
        result = add(result, scale(0.5 * spec, light_color));
      }
      return mul(result, vec3_of(o, "objectColor"));
    }
    case LightingModel::materials: {
      const D3 ambient = mul(vec3_of(o, "light.ambient"), vec3_of(o, "material.ambient"));
      const D3 norm = normalize(p.normal);
      const D3 light_dir = normalize(sub(vec3_of(o, "light.position"), frag_pos));
      const double diff = std::max(dot(norm, light_dir), 0.0);
      const D3 diffuse = mul(vec3_of(o, "light.diffuse"), scale(diff, vec3_of(o, "material.diffuse")));
      const D3 view_dir = normalize(sub(view_pos(o, camera), frag_pos));
      const D3 reflect_dir = reflect(scale(-1, light_dir), norm);
      const double spec = spec_pow(std::max(dot(view_dir, reflect_dir), 0.0), float_of(o, "material.shininess"));
      const D3 specular = mul(vec3_of(o, "light.specular"), scale(spec, vec3_of(o, "material.specular")));
      return add(add(ambient, diffuse), specular);
    }
  }
  return {0, 0, 0};
}

}  // namespace sc
