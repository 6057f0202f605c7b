#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    vec4 p = vec4(aPos, 1.0);
    // camera first, then the object's own transform
    gl_Position = projection * view * p * model;
}
