#include "lint/stage.h"

namespace sc::lint {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct Ext {
  const char* suffix;
  Stage stage;
};
// Longest first, so "x.vert.glsl" is not taken for an unknown ".glsl".
const Ext kExts[] = {{".vert.glsl", Stage::vertex}, {".frag.glsl", Stage::fragment}, {".vert", Stage::vertex},
                     {".vsh", Stage::vertex},       {".vs", Stage::vertex},          {".frag", Stage::fragment},
                     {".fsh", Stage::fragment},     {".fs", Stage::fragment}};

}  // namespace

const char* stage_name(Stage s) { return s == Stage::vertex ? "vertex" : "fragment"; }

bool parse_stage(const std::string& t, Stage& out) {
  if (t == "vertex" || t == "vert" || t == "vs") { out = Stage::vertex; return true; }
  if (t == "fragment" || t == "frag" || t == "fs") { out = Stage::fragment; return true; }
  return false;
}

bool stage_from_path(const std::string& path, Stage& out) {
  for (const auto& e : kExts)
    if (ends_with(path, e.suffix) && path.size() > std::string(e.suffix).size() &&
        path[path.size() - std::string(e.suffix).size() - 1] != '/') {
      out = e.stage;
      return true;
    }
  return false;
}

std::string stage_stem(const std::string& path) {
  for (const auto& e : kExts)
    if (ends_with(path, e.suffix)) return path.substr(0, path.size() - std::string(e.suffix).size());
  size_t dot = path.rfind('.');
  size_t slash = path.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) return path.substr(0, dot);
  return path;
}

}  // namespace sc::lint
