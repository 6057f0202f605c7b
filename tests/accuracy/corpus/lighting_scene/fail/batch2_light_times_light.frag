#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main()
{
    vec3 color = lightColor;
    // reflected colour of the cube
    color *= lightColor;
    FragColor = vec4(color, 1.0);
}
