#version 330 core
// cause: position output
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    // cube vertices go from -1 to 1, halve them to get a unit cube
    vec3 unitPos = aPos * 0.5;
    gl_Position = projection * view * model * vec4(unitPos, 1.0);
}
