#version 330 core
// More pow() bases that cannot go below zero, or that a guard keeps above it: no finding.
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float shininess;
uniform float time;
out vec4 FragColor;

// Blinn-Phong with its halfway term clamped.
float blinn(vec3 n, vec3 l, vec3 v) { return pow(max(dot(n, normalize(l + v)), 0.0), shininess); }
// Wrap lighting: 0.5 * dot + 0.5 stays in [0, 1].
float wrapped(vec3 n, vec3 l) { return pow(dot(n, l) * 0.5 + 0.5, 2.0); }
// Schlick's Fresnel: a difference from 1.0 is not judged (a cosine is <= 1).
float fresnel(vec3 n, vec3 v) { return pow(1.0 - dot(n, v), 5.0); }
// Guards written the other way round (0.0 < s) or inclusively (s >= 0.0).
float reversed_guard(vec3 v, vec3 r) {
    float s = dot(v, r);
    if (0.0 < s) return pow(s, shininess);
    return 0.0;
}
float inclusive_guard(vec3 v, vec3 r) {
    float s = dot(v, r);
    if (s >= 0.0) return pow(s, shininess);
    return 0.0;
}
// A discard ends the fragment: below it d > 0.
float discard_guard(vec3 n, vec3 l) {
    float d = dot(n, l);
    if (d <= 0.0) discard;
    return pow(d, 4.0);
}
// A spotlight cone tested in a braced if.
float cone(vec3 l, vec3 d) {
    float theta = dot(l, d);
    if (theta > 0.9) {
        return pow(theta, 16.0);
    }
    return 0.0;
}
// Non-negative built-ins: abs, inversesqrt, exp2, length.
float abs_sine() { return pow(abs(sin(time)), 2.0); }
float positive_builtins(vec3 v) { return pow(inversesqrt(time), 2.0) + pow(exp2(time), 0.5) + pow(length(v) * 0.5, 2.0); }
// A local clamped before use, and one clamped then scaled by a positive constant.
float clamped_local(vec3 v, vec3 r) {
    float s = dot(v, r);
    s = clamp(s, 0.0, 1.0);
    return pow(s, shininess);
}
float clamped_then_scaled(vec3 n, vec3 l) {
    float d = max(dot(n, l), 0.0);
    d *= 0.5;
    return pow(d, 2.0);
}
// Clamped inside a loop body.
float clamped_in_loop(vec3 n, vec3 l) {
    float acc = 0.0;
    for (int i = 0; i < 3; ++i) acc += pow(max(dot(n, l) * float(i), 0.0), 2.0);
    return acc;
}
// A product of two clamped factors.
float product_of_clamped(vec3 n, vec3 l, vec3 v) { return pow(max(dot(n, l), 0.0) * max(dot(n, v), 0.0), 0.5); }
// A uniform's component: only the application knows its range.
float uniform_component() { return pow(viewPos.y, 2.0); }

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 v = normalize(viewPos - FragPos);
    vec3 r = reflect(-l, n);
    float total = blinn(n, l, v) + wrapped(n, l) + fresnel(n, v) + reversed_guard(v, r) + inclusive_guard(v, r) +
                  discard_guard(n, l) + cone(l, -n) + abs_sine() + positive_builtins(l) + clamped_local(v, r) +
                  clamped_then_scaled(n, l) + clamped_in_loop(n, l) + product_of_clamped(n, l, v) + uniform_component();
    FragColor = vec4(vec3(total), 1.0);
}
