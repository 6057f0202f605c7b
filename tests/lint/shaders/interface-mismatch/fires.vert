#version 330 core
layout (location = 0) in vec3 aPos;
out vec3 Normal;
flat out vec3 Color;
void main()
{
    gl_Position = vec4(aPos, 1.0);
    Normal = aPos;
    Color = aPos;
}
