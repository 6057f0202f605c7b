#version 330 core
out vec4 FragColor;
#include "nowhere.glsl"
void main()
{
    FragColor = vec4(1.0);
}
