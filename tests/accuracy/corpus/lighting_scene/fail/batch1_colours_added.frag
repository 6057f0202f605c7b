#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 lit = lightColor + objectColor;   // combine light and object
    FragColor = vec4(lit, 1.0);
}
