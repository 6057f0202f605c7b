#version 330 core
in vec3 Normal;
flat in vec3 Color;
out vec4 FragColor;
void main()
{
    FragColor = vec4(Normal + Color, 1.0);
}
