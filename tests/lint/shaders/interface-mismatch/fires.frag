#version 330 core
in vec4 Normal; // EXPECT: interface-mismatch
in vec3 Color; // EXPECT: interface-mismatch
out vec4 FragColor;
void main()
{
    FragColor = Normal + vec4(Color, 1.0);
}
