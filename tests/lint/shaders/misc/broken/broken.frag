#version 330 core
in vec3 FragPos;
out vec4 FragColor;
void main()
{
    vec3 c = lightColr * FragPos;
    float x = 1.0 + true;
    FragColor = vec4(c, x);
}
