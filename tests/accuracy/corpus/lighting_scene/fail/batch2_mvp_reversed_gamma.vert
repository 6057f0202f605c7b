#version 330 core
// cause: position output
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    mat4 mvp = model * view * projection;   // "model view projection"
    gl_Position = mvp * vec4(aPos, 1.0);
}
