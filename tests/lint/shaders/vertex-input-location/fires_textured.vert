#version 330 core
// On the textured cube: texture coordinates one location off, so every fragment samples texel (0, 0).
layout (location = 0) in vec3 aPos;
layout (location = 3) in vec2 aTexCoords; // EXPECT: warning@:31 vertex-input-location "'aTexCoords' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
out vec2 TexCoords;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    TexCoords = aTexCoords;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
