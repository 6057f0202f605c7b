#version 330 core
in vec3 Normal;
in vec3 FragPos;
out vec4 FragColor;
#include "lighting.glsl"
#include <common.glsl>
void main()
{
    FragColor = vec4(vec3(specular(normalize(Normal), FragPos) * gain()), 1.0);
}
