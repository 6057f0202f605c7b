#version 330 core
// Exact comparisons that are meant: roundings, selections, texels, bit casts, sentinels,
// constants, booleans and integers. No finding.
in vec3 Normal;
in vec2 uv;
flat in int objectId;
uniform float mode;
uniform sampler2D tex;
uniform int count;
uniform uint mask;
out vec4 FragColor;
const float kHalf = 0.5;
bool is_zero(float x) { return x == 0.0; }  // a parameter: only the caller knows what it holds

void main()
{
    vec3 c = vec3(0.0);
    // Roundings and signs give exact values.
    if (round(uv.x * 4.0) == 2.0) c.r += 0.01;
    if (ceil(uv.y * 8.0) == 3.0) c.r += 0.02;
    if (trunc(uv.x * 2.0) != 0.0) c.r += 0.03;
    if (roundEven(uv.y) == 0.0) c.r += 0.04;
    if (sign(dot(Normal, Normal) - 1.0) == -1.0) c.r += 0.05;
    // Selections return one of their operands unchanged.
    if (max(uv.x, uv.y) == uv.x) c.r += 0.06;
    if (min(uv.x, 1.0) == 1.0) c.r += 0.07;
    if (abs(uv.x) == 1.0) c.r += 0.08;
    if ((uv.x > 0.5 ? mode : 1.0) == 1.0) c.r += 0.09;
    // Texels and bit casts are exact where they come from.
    if (texelFetch(tex, ivec2(0), 0).a == 0.0) c.g += 0.01;
    if (textureLod(tex, uv, 0.0).r == 1.0) c.g += 0.02;
    if (intBitsToFloat(count) == 0.0) c.g += 0.03;
    if (uintBitsToFloat(mask) == 1.0) c.g += 0.04;
    // A "not found yet" sentinel: the local starts at -1.0 and the test asks whether a branch set it.
    float best = -1.0;
    for (int i = 0; i < 4; ++i)
        if (uv.x > float(i) * 0.25) best = uv.x * float(i);
    if (best == -1.0) c.g += 0.05;
    // A constant expression folds exactly; a pixel centre is exact; a local copy of a uniform is a flag.
    if (kHalf * 2.0 == 1.0) c.g += 0.06;
    if (gl_FragCoord.x == 0.5) c.g += 0.07;
    float m = mode;
    if (m == 2.0) c.g += 0.08;
    if (is_zero(uv.x)) c.g += 0.09;
    // Booleans, integers and bit masks are not floating point.
    if ((uv.x > 0.5) == (uv.y > 0.5)) c.b += 0.01;
    if (count * 2 == 4) c.b += 0.02;
    if ((mask & 4u) == 4u) c.b += 0.03;
    if (objectId == 3) c.b += 0.04;
    // An ordering comparison of a computed value is not an equality.
    if (uv.x * 2.0 < 1.0) c.b += 0.05;
    FragColor = vec4(c, 1.0);
}
