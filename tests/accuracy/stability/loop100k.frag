#version 330 core
// 100000 iterations adding 1e-5 each: s = 1.0 when every iteration runs, 0.65535 on llvmpipe.
out vec4 FragColor;
uniform float step;

void main()
{
    float s = 0.0;
    for (int i = 0; i < 100000; ++i) s += step;
    // Varies across the image: a constant render cannot be a golden.
    float v = s * (0.25 + gl_FragCoord.x / 16.0);
    FragColor = vec4(v, v, v, 1.0);
}
