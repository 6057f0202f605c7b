#version 450 core
// Compatibility macros: a name the file #defines is the macro, not the removed built-in.
#define texture2D texture
#define textureCube(s, d) texture(s, d)
layout(location = 0) in vec2 uv;
layout(location = 1) in vec3 dir;
layout(location = 0) out vec4 FragColor;
uniform sampler2D tex;
uniform samplerCube sky;
void main()
{
    FragColor = texture2D(tex, uv) + textureCube(sky, dir);
}
