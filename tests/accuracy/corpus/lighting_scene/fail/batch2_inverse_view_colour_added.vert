#version 330 core
// cause: position object-colour
layout (location = 0) in vec3 aPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    mat4 cam = inverse(view);   // camera matrix
    gl_Position = projection * cam * model * vec4(aPos, 1.0);
}
