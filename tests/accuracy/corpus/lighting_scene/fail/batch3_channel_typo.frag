#version 330 core
// cause: light-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    float r = lightColor.r * objectColor.r;
    float g = lightColor.g * objectColor.g;
    float b = lightColor.g * objectColor.b;
    FragColor = vec4(r, g, b, 1.0);
}
