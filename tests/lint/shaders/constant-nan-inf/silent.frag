#version 330 core
out vec4 FragColor;
uniform float d;
void main()
{
    float a = 1.0 / 2.0;
    float b = pow(2.0, 0.5);
    vec3 n = normalize(vec3(1.0, 0.0, 0.0));
    FragColor = vec4(n * a * b / d, 1.0);
}
