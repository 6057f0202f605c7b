#version 330 core
// Bounds llvmpipe runs in full, or that the rule does not judge. llvmpipe counts the passes of
// every loop of an invocation together, so these stay under 65535 in all (about 60200).
out vec4 FragColor;
uniform float step_;
uniform int count;

void main()
{
    float x = 0.0;
    for (int i = 0; i < 30000; ++i) { x += step_; }
    for (int i = 0; i < 100000; i += 10) { x += step_; }
    for (int i = 0; i < count; ++i) { x += step_; }
    for (int i = 1; i < 1000000; i *= 2) { x += step_; }
    for (int i = 0; i < 64; ++i) { x += step_; }
    for (int i = 0; i < 40000; i += 2) { x += step_; }
    int j = 0;
    while (j < 100) { x += step_; j++; }
    for (int i = 0; i < 100000; i += count) { x += step_; }
    FragColor = vec4(x);
}
