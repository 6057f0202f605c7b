#version 330 core
// pow() bases that are negative by construction and reach pow() unclamped: one function a case
// (and the differences the rule leaves alone since the held-out corpus's hand check).
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float shininess;
out vec4 FragColor;

float direct(vec3 v, vec3 r) {
    return pow(dot(v, r), shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
}
float through_local(vec3 v, vec3 r) {
    float s = dot(v, r);
    return pow(s, shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is 's' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
}
float assigned_later(vec3 v, vec3 r) {
    float s = 0.0;
    s = dot(v, r);
    return pow(s, 8.0); // EXPECT: warning@:12 pow-unclamped-base "it is 's' (a dot product)"
}
float clamped_then_overwritten(vec3 v, vec3 r) {
    float s = max(dot(v, r), 0.0);
    s = dot(v, r);
    return pow(s, 8.0); // EXPECT: warning@:12 pow-unclamped-base "it is 's' (a dot product)"
}
float one_branch_unclamped(vec3 v, vec3 r, bool b) {
    float s = max(dot(v, r), 0.0);
    if (b) s = dot(v, r);
    return pow(s, 8.0); // EXPECT: warning@:12 pow-unclamped-base "it is 's' (a dot product)"
}
float difference(float a, float b) {
    return pow(a - b, 2.0); // not judged: a difference (see the rule's comment)
}
float negation(float a) {
    return pow(-a, 2.0); // EXPECT: warning@:12 pow-unclamped-base "it is a negation and nothing clamps it"
}
float sine(float t) {
    return pow(sin(t), 3.0); // EXPECT: warning@:12 pow-unclamped-base "it is a sine, cosine or tangent and nothing clamps it"
}
float cosine_local(float t) {
    float c = cos(t) * 0.5;
    return pow(c, 3.0); // EXPECT: warning@:12 pow-unclamped-base "it is 'c' (a sine, cosine or tangent)"
}
vec3 direction(vec3 n) {
    return pow(normalize(n), vec3(2.0)); // EXPECT: warning@:12 pow-unclamped-base "it is a direction vector and nothing clamps it"
}
vec3 reflected(vec3 i, vec3 n) {
    vec3 r = reflect(i, n);
    return pow(r, vec3(2.0)); // EXPECT: warning@:12 pow-unclamped-base "it is 'r' (a direction vector)"
}
float product_with_dot(vec3 v, vec3 r) {
    return pow(0.5 * dot(v, r), 4.0); // EXPECT: warning@:12 pow-unclamped-base "it is a dot product"
}
float sum_with_dot(vec3 v, vec3 r) {
    return pow(dot(v, r) + 0.1, 4.0); // EXPECT: warning@:12 pow-unclamped-base "it is a dot product"
}
float ternary(vec3 v, vec3 r, bool b) {
    return pow(b ? dot(v, r) : 1.0, 4.0); // EXPECT: warning@:12 pow-unclamped-base "it is a dot product"
}
float swizzled(vec3 a, vec3 b) {
    vec3 d = a - b;
    return pow(d.x, 2.0); // not judged: a difference (see the rule's comment)
}
float compound_minus(float a) {
    float x = 1.0;
    x -= a;
    return pow(x, 2.0); // not judged: a difference (see the rule's comment)
}
float compound_times(vec3 v, vec3 r) {
    float x = 2.0;
    x *= dot(v, r);
    return pow(x, 2.0); // EXPECT: warning@:12 pow-unclamped-base "it is 'x' (a dot product)"
}
float loop_carried(vec3 v, vec3 r) {
    float x = 1.0;
    float acc = 0.0;
    for (int i = 0; i < 4; ++i) {
        acc += pow(x, 2.0); // EXPECT: warning@:16 pow-unclamped-base "it is 'x' (a dot product)"
        x = dot(v, r);
    }
    return acc;
}
float minimum(vec3 v, vec3 r) {
    return pow(min(dot(v, r), 1.0), 2.0); // EXPECT: warning@:12 pow-unclamped-base "it is a dot product"
}
vec3 constructor_of_difference(float a, float b) {
    return pow(vec3(a - b), vec3(2.0)); // not judged: a difference (see the rule's comment)
}
float decrement(float a) {
    float x = a;
    x--;
    return pow(x, 2.0); // not judged: a difference (see the rule's comment)
}

float square_of_component(vec3 r) {
    vec3 d = normalize(r);
    return pow(d.x, 2.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a direction vector and nothing clamps it (the result is undefined for x < 0); to square it, write x * x"
}
float one_minus_length(vec3 d) {
    return pow(1.0 - length(d), 4.0); // not judged: a difference (see the rule's comment)
}
float guarded_the_other_way(float a, float b) {
    if (a <= b) return pow(a - b, 3.0); // not judged: a difference (see the rule's comment)
    return 0.0;
}
float early_return_the_other_way(vec3 v, vec3 r) {
    float c = dot(v, r);
    if (c > 0.5) return 1.0;  // below here c <= 0.5: still may be negative
    return pow(c, 8.0); // EXPECT: warning@:12 pow-unclamped-base "it is 'c' (a dot product)"
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 v = normalize(viewPos - FragPos);
    vec3 r = reflect(-l, n);
    // The two-line form of the Phong lab, clamped where it is used: fine (silent.frag), and here unclamped:
    float spec = pow(dot(v, r), shininess); // EXPECT: warning@:18 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it"
    float total = spec + direct(v, r) + through_local(v, r) + assigned_later(v, r) + clamped_then_overwritten(v, r) +
                  one_branch_unclamped(v, r, n.x > 0.5) + difference(n.x, n.y) + negation(n.z) + sine(n.x) +
                  cosine_local(n.y) + direction(n).x + reflected(l, n).y + product_with_dot(v, r) + sum_with_dot(v, r) +
                  ternary(v, r, n.y > 0.5) + swizzled(v, r) + compound_minus(n.x) + compound_times(v, r) +
                  loop_carried(v, r) + minimum(v, r) + constructor_of_difference(n.x, n.z).x + decrement(n.y) +
                  square_of_component(reflect(-l, n)) + one_minus_length(l) + guarded_the_other_way(n.x, n.y) +
                  early_return_the_other_way(v, r);
    FragColor = vec4(vec3(total), 1.0);
}
