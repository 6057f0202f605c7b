#version 330 core
in vec3 gPos;
out vec4 FragColor;
uniform vec3 wireColor;
void main()
{
    FragColor = vec4(wireColor * gPos, 1.0);
}
