#version 330 core
// A pair with structs, arrays and samplers for the case-uniform-undeclared cases.
layout (location = 0) in vec3 aPos;
layout (location = 2) in vec2 aTexCoords;
out vec2 TexCoords;
out float Wave;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform float time;                 // only the vertex stage declares it
uniform vec3 offset;                // declared in both stages, used in both
uniform float unusedScale;          // NOLINT(unused-uniform): declared here, read nowhere
void main()
{
    TexCoords = aTexCoords;
    Wave = sin(time);
    gl_Position = projection * view * model * vec4(aPos + offset, 1.0);
}
