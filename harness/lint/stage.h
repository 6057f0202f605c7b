// Shader stages and how a file name says which one it is.
#pragma once
#include <string>

namespace sc::lint {

enum class Stage { vertex, fragment };

const char* stage_name(Stage s);  // "vertex" / "fragment"
// "vertex"/"vert"/"vs", "fragment"/"frag"/"fs" -> Stage.
bool parse_stage(const std::string& text, Stage& out);
// From the extension: .vert .vs .vsh, .frag .fs .fsh, and x.vert.glsl / x.frag.glsl.
bool stage_from_path(const std::string& path, Stage& out);
// The path without its stage extension ("shaders/phong.vert.glsl" -> "shaders/phong"): files
// with the same stem in one folder are linked as a pair.
std::string stage_stem(const std::string& path);

}  // namespace sc::lint
