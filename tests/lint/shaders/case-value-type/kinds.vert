#version 330 core
// The pair the new case-value-type cases bind: one uniform of each kind a case can set.
layout (location = 0) in vec3 aPos;
layout (location = 2) in vec2 aTexCoords;
out vec2 TexCoords;
out vec3 Tint;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform float time;     // only the vertex stage declares it
uniform mat4 bend;
void main()
{
    TexCoords = aTexCoords;
    Tint = vec3(time);
    gl_Position = projection * view * model * bend * vec4(aPos, 1.0);
}
