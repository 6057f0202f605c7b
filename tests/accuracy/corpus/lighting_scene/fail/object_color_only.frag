#version 330 core
// cause: light-colour
// Example 20: the object reflects the light's colour, no shading yet.
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    FragColor = vec4(objectColor, 1.0);
}
