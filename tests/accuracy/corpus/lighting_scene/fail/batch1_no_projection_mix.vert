#version 330 core
// cause: position output
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    gl_Position = view * model * vec4(aPos, 1.0);
}
