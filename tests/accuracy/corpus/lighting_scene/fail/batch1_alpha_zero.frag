#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 lightColor;
uniform vec3 objectColor;

void main()
{
    vec3 col = lightColor * objectColor;
    FragColor = vec4(col, 0.0); // alpha
}
