#version 330 core
// The lamp cube stays white whatever the lighting.
out vec4 FragColor;

void main()
{
    FragColor = vec4(1.0);
}
