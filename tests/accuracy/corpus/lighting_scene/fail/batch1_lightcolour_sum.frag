#version 330 core
// cause: light-colour output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColour;

void main()
{
    FragColor = vec4(lightColour + objectColor, 1.0);
}
