#version 330 core
// On the textured cube: texture coordinates at the normals' location (texture-coordinates says
// so in the fragment shader too).
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec2 aTexCoords; // EXPECT: warning@:31 vertex-input-location "'aTexCoords' is at location 1, where the cube feeds normals (texture coordinates are at 2): use layout (location = 2)"
out vec2 TexCoords; // EXPECT: note@:10 texture-coordinates
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    TexCoords = aTexCoords;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
