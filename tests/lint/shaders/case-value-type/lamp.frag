#version 330 core
out vec4 FragColor;
uniform vec3 lampColor;
uniform float glow;
uniform int level;
void main()
{
    FragColor = vec4(lampColor * glow * float(level), 1.0);
}
