#version 330 core
// cause: light-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightcolor;

void main()
{
    FragColor = vec4(lightcolor * objectColor, 1.0);
}
