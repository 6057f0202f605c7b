#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

#define OPACITY float(1/2) + float(1/2)

void main()
{
    vec3 rgb = lightColor * objectColor;
    FragColor = vec4(rgb, OPACITY);
}
