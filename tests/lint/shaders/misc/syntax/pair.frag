#version 330 core
in vec3 Color;
out vec4 FragColor;
uniform vec3 tint;
void main()
{
    vec3 c = Color * ;
    FragColor = vec4(c * tint, 1.0);
}
