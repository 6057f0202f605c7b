#version 330 core
// Literal and variable integer divisions whose quotient stays an integer: what it goes to
// decides, whatever the statement's qualifiers (lowp, no type word at all).
out vec4 FragColor;
uniform int count;
uniform sampler2D tex;
float weights[5/2] = float[](0.25, 0.75);

int halved() { return 7/2; }

void main()
{
    int q;
    q = 7/2;
    lowp int k = 7/2;
    float sum = 0.0;
    for (int i = 0; i < 5/2; ++i) sum += weights[i];
    if (count == 7/2) sum += 1.0;
    float picked = weights[7/4];
    ivec2 texel = ivec2(gl_FragCoord.xy) / 2 + ivec2(9/4);
    int clamped = max(count / 2, 1);
    int magnitude = abs(count / 3);
    // Rounding down to a multiple of 2 on purpose: only literal arithmetic is followed.
    float even = float(count / 2 * 2);
    // floor() and trunc() drop the fraction anyway.
    float layer = floor(count / 2048) + trunc(count / 16);
    FragColor = vec4(float(q + k + halved() + clamped + magnitude) + sum + picked + even + layer) +
                texelFetch(tex, texel, 0);
}
