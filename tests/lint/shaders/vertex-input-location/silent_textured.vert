#version 330 core
// The lighting-maps layout on the textured cube: texture coordinates at location 2.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec2 aTexCoords;
out vec2 TexCoords;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    TexCoords = aTexCoords + 0.0 * aNormal.xy;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
