#version 330 core
// The else side of a guard that bounds the base from below when it is true: there the base
// may still be negative.
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform float shininess;
out vec4 FragColor;

float ternary_else(vec3 n, vec3 l) {
    float s = dot(n, l);
    return s > 0.5 ? 1.0 : pow(s, shininess); // EXPECT: warning@:28 pow-unclamped-base "pow() base may be negative: it is 's' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
}
float if_else(vec3 n, vec3 l) {
    float s = dot(n, l);
    float b;
    if (s >= 0.5) b = 1.0;
    else b = pow(s, shininess); // EXPECT: warning@:14 pow-unclamped-base "pow() base may be negative: it is 's' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    return b;
}
// Only one part of an && need be false in the else branch.
float and_else(vec3 n, vec3 l, float cutoff) {
    float s = dot(n, l);
    if (cutoff < 1.0 && s <= 0.0) return 0.0;
    else return pow(s, shininess); // EXPECT: warning@:17 pow-unclamped-base "pow() base may be negative: it is 's' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    FragColor = vec4(vec3(ternary_else(n, l) + if_else(n, l) + and_else(n, l, 0.5)), 1.0);
}
