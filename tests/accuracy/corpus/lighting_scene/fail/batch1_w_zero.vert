#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    // aPos is a vertex -> vec4
    vec4 p = vec4(aPos, 0.0);
    gl_Position = projection * view * model * p;
}
