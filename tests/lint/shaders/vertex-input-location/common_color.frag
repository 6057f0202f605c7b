#version 330 core
// The fragment shader of the cases below whose vertex shader passes a colour on.
in vec3 vColor;
out vec4 FragColor;
void main()
{
    FragColor = vec4(vColor, 1.0);
}
