#version 330 core
out vec4 FragColor;
uniform float step_;
void main()
{
    float x = 0.0;
    for (int i = 0; i < 65535; ++i) { x += step_; }
    for (int i = 0; i < 100000; i += 10) { x += step_; }
    FragColor = vec4(x);
}
