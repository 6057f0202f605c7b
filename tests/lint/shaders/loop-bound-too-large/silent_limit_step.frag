#version 330 core
// The one loop of this shader runs 65535 iterations (0, 2, ..., 131068): what llvmpipe allows.
out vec4 FragColor;
uniform float step_;

void main()
{
    float x = 0.0;
    for (int i = 0; i < 131070; i += 2) { x += step_; }
    FragColor = vec4(x);
}
