#version 330 core
// pow() bases that a sine or a cosine offset into [0, 1], and squares: never negative, no finding.
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform float time;
out vec4 FragColor;

// 0.5 + 0.5 * sin(t) and cos(t) * 0.5 + 0.5 are in [0, 1]; sin(t) + 1.0 in [0, 2].
float pulse() { return pow(0.5 + 0.5 * sin(time), 2.0); }
float wave() { return pow(cos(time) * 0.5 + 0.5, 3.0); }
float shifted() { return pow(sin(time * 3.0) + 1.0, 4.0); }
// A square of anything: s * s.
float squared_local(vec3 n, vec3 l) {
    float s = dot(n, l);
    return pow(s * s, 4.0);
}
float squared_call(vec3 n, vec3 l) { return pow(dot(n, l) * dot(n, l), 2.0); }
// A member of a local struct clamped where it is set.
struct Terms { float diff; float spec; };
float member_clamped(vec3 n, vec3 l) {
    Terms t;
    t.spec = max(dot(n, l), 0.0);
    t.diff = dot(n, l);
    return pow(t.spec, 8.0);
}
// The whole struct set again after a member was.
float member_overwritten(vec3 n, vec3 l) {
    Terms t;
    t.spec = dot(n, l);
    t = Terms(0.5, 0.25);
    return pow(t.spec, 8.0);
}
// max() with a negative bound and a non-negative one.
float double_max(vec3 n, vec3 l) { return pow(max(max(dot(n, l), -1.0), 0.0), 2.0); }

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    float total = pulse() + wave() + shifted() + squared_local(n, l) + squared_call(n, l) + member_clamped(n, l) +
                  member_overwritten(n, l) + double_max(n, l);
    FragColor = vec4(vec3(total), 1.0);
}
