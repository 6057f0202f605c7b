#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    // camera first, then the lens, then the object
    mat4 camera = view * projection;
    vec4 worldPosition = model * vec4(aPos, 1.0);
    gl_Position = camera * worldPosition;
}
