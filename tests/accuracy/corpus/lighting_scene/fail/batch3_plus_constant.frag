#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // a bit extra so the dark side is not flat black later
    FragColor = vec4(lightColor * objectColor + 0.1, 1.0);
}
