#version 330 core
// Constants next to a domain edge that still fold to finite values, and NaN/Inf look-alikes
// the front end never folds: no finding.
out vec4 FragColor;
uniform float u;
uniform vec3 dir;
// A macro that is never expanded is not code.
#define UNUSED_INF (1.0 / 0.0)
// A large finite stand-in for "infinitely far".
const float kFar = 1e30;

void main()
{
    // The length of a zero vector is 0 (only normalize divides by it).
    float a = length(vec3(0.0));
    // A zero numerator is fine.
    float b = 0.0 / 2.0;
    vec3 c = vec3(0.0) / 2.0;
    // A guarded division of a uniform is not a constant.
    float d = 1.0 / max(u, 1e-4);
    // The edges of sqrt, inversesqrt, log, acos and asin are inside their domains.
    float e = sqrt(0.0) + inversesqrt(1.0) + log(1.0) + log2(1.0) + acos(1.0) + asin(-1.0);
    // pow(0, y) is defined for y > 0.
    float f = pow(0.0, 2.0);
    // atan(y, 0) is defined for y != 0: pi / 2.
    float g = atan(1.0, 0.0);
    // Large but finite: tan near pi / 2, exp(80), a literal near the float maximum, 1 / 1e-30.
    float h = tan(1.5) + exp(80.0) + 3.0e38 + 1.0 / 1e-30;
    // A tiny but non-zero vector normalizes.
    vec3 n = normalize(vec3(0.0, 0.0, 1e-3));
    // A deliberate infinity from its bits: defined for an infinity encoding and not folded.
    float inf = intBitsToFloat(0x7f800000);
    // Runtime checks of a uniform, not constants.
    float k = (isnan(u) || isinf(u)) ? 0.0 : u;
    // normalize of a uniform: not a constant.
    vec3 l = normalize(dir);
    // Disabled code is not compiled.
#if 0
    float z = 0.0 / 0.0;
#endif
    float m = mod(5.0, 3.0) + smoothstep(0.0, 1.0, 0.5) + kFar;
    FragColor = vec4(a + b + c.x + d + e + f + g + h + n.z + min(inf, 1.0) + k + l.x + m);
}
