#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // multiply the light's colour with the object's colour
    float reflected = dot(lightColor, objectColor);
    FragColor = vec4(vec3(reflected), 1.0);
}
