#version 330 core
in vec3 Normal;
out vec4 FragColor;
void main()
{
    vec3 c = vec3(0.0);
    if (Normal.z == 1.0) c = vec3(1.0); // EXPECT: warning@:18 float-equality "floating-point comparison with '==': exact"
    if (Normal.x != Normal.y) c.g = 0.5; // EXPECT: warning@:18 float-equality "floating-point comparison with '!=': exact"
    FragColor = vec4(c, 1.0);
}
