#version 450 core
in block { vec4 Color; } In;
out vec4 FragColor;
void main()
{
    FragColor = In.Color;
}
