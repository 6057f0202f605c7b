#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 colour = lightColor * objectColor;
    FragColor = vec4(1.0, colour);   // opaque
}
