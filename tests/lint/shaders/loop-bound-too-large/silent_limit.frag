#version 330 core
// The one loop of this shader runs 65535 iterations, exactly what llvmpipe allows.
out vec4 FragColor;
uniform float step_;
#define LIMIT 65535

void main()
{
    float x = 0.0;
    for (int i = 0; i < LIMIT; ++i) { x += step_; }
    FragColor = vec4(x);
}
