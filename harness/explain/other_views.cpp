#include "explain/other_views.h"

#include <cctype>
#include <cmath>

namespace sc {
namespace {

Vec3 turned(const Vec3& v, const Vec3& axis_in, double degrees) {
  // Rodrigues' rotation of v about the unit axis.
  const double len = std::sqrt(axis_in[0] * axis_in[0] + axis_in[1] * axis_in[1] + axis_in[2] * axis_in[2]);
  if (len == 0) return v;
  const Vec3 k{axis_in[0] / len, axis_in[1] / len, axis_in[2] / len};
  const double a = degrees * 3.14159265358979323846 / 180.0, c = std::cos(a), s = std::sin(a);
  const double dot = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  const Vec3 cross{k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = v[i] * c + cross[i] * s + k[i] * dot * (1 - c);
  return out;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// lightPos, light.position, pointLights[1].position: a light's place in the world.
bool is_light_position(const UniformValue& u) {
  if (u.values.size() != 3 || u.texture) return false;
  std::string name;
  for (char ch : u.name) name += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (name == "viewpos") return false;  // the camera's, moved with it
  return ends_with(name, "pos") || ends_with(name, "position");
}

double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 unit(const Vec3& v) {
  const double len = std::sqrt(dot3(v, v));
  return len > 0 ? Vec3{v[0] / len, v[1] / len, v[2] / len} : v;
}

void place_lights(CaseSpec& spec, const Vec3& at) {
  for (ObjectSpec& o : spec.objects)
    for (UniformValue& u : o.uniforms)
      if (is_light_position(u)) u.values = {at[0], at[1], at[2]};
}

}  // namespace

CaseSpec highlight_view(const CaseSpec& spec) {
  CaseSpec out = spec;
  if (spec.objects.empty()) return out;
  const Transform& t = spec.objects[0].model;
  const Vec3& c = spec.camera.position;
  Vec3 best_p{0, 0, 0}, best_n{0, 0, 1};
  double best = -2;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      // The face's centre and normal in the world: the lab's cube is [-0.5, 0.5]^3, scaled,
      // turned and moved (a normal goes through the inverse scale).
      Vec3 p{0, 0, 0}, n{0, 0, 0};
      p[static_cast<size_t>(axis)] = 0.5 * sign * t.scale[static_cast<size_t>(axis)];
      n[static_cast<size_t>(axis)] = t.scale[static_cast<size_t>(axis)] != 0 ? sign / t.scale[static_cast<size_t>(axis)] : sign;
      p = turned(p, t.axis, t.degrees);
      n = unit(turned(n, t.axis, t.degrees));
      for (int i = 0; i < 3; ++i) p[static_cast<size_t>(i)] += t.translate[static_cast<size_t>(i)];
      const Vec3 to_camera = unit({c[0] - p[0], c[1] - p[1], c[2] - p[2]});
      if (dot3(n, to_camera) > best) best = dot3(n, to_camera), best_p = p, best_n = n;
    }
  const Vec3 v{c[0] - best_p[0], c[1] - best_p[1], c[2] - best_p[2]};
  const double along = 2 * dot3(best_n, v);
  place_lights(out, {best_p[0] + along * best_n[0] - v[0], best_p[1] + along * best_n[1] - v[1],
                     best_p[2] + along * best_n[2] - v[2]});
  return out;
}

CaseSpec other_view(const CaseSpec& spec, const OtherView& v) {
  CaseSpec out = spec;
  Camera& cam = out.camera;
  Vec3 offset{cam.position[0] - cam.target[0], cam.position[1] - cam.target[1], cam.position[2] - cam.target[2]};
  offset = turned(offset, cam.up, v.camera_degrees);
  for (int i = 0; i < 3; ++i) cam.position[i] = cam.target[i] + offset[i];
  for (ObjectSpec& o : out.objects)
    for (UniformValue& u : o.uniforms) {
      if (!is_light_position(u)) continue;
      const Vec3 p = turned({u.values[0], u.values[1], u.values[2]}, {0, 1, 0}, v.light_degrees);
      for (int i = 0; i < 3; ++i) u.values[static_cast<size_t>(i)] = p[static_cast<size_t>(i)];
    }
  return out;
}

}  // namespace sc
