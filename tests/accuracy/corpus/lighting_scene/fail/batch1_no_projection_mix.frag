#version 330 core
// cause: position output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    // blend light and object colour
    FragColor = vec4(mix(lightColor, objectColor, 0.5), 1.0);
}
