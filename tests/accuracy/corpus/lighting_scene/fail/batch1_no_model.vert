#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    mat4 pv = projection * view;
    gl_Position = pv * vec4(aPos, 1.0);
}
