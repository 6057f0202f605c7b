#version 330 core
in vec3 Normal;
out vec4 FragColor;
uniform int mode;
void main()
{
    vec3 c = vec3(0.0);
    if (abs(Normal.z - 1.0) < 1e-5) c = vec3(1.0);
    if (mode == 2) c.g = 0.5;
    FragColor = vec4(c, 1.0);
}
