#version 410 core
// Matched by location: its input and output have layout (location = N) too.
layout (location = 3) in vec3 vColor;
layout (location = 0) out vec4 FragColor;
void main()
{
    FragColor = vec4(vColor, 1.0);
}
