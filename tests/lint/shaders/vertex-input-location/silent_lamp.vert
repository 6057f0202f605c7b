#version 330 core
// The lamp reads positions only; a vec4 input at a 3-float attribute gets w = 1 (no problem).
layout (location = 0) in vec4 aPos;
out vec3 vColor;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    vColor = vec3(1.0);
    gl_Position = projection * view * model * aPos;
}
