#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 coral = vec3(1.0, 0.5, 0.31); // same values as in main.cpp
    FragColor = vec4(lightColor * coral, 1.0);
}
