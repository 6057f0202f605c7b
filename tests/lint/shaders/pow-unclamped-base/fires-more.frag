#version 330 core
// More pow() bases that may be negative: every reason the rule gives, each built-in that can
// go below zero, a macro, an array element, guards that bound the wrong thing, and offsets too
// small to cover a unit value.
#define SPEC(v, r, e) pow(dot(v, r), e)
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float shininess;
uniform float time;
uniform float eta;
uniform float blend;
out vec4 FragColor;
const float kBase = -0.5;

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 v = normalize(viewPos - FragPos);
    vec3 r = reflect(-l, n);
    float acc = 0.0;
    // Negative constants: a literal, a const and a local that holds one.
    acc += pow(-0.5, shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a negative constant and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(kBase, shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is 'kBase' (a negative constant) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    float k = -0.25;
    acc += pow(k, shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is 'k' (a negative constant) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    // Trigonometry: tan, asin, sinh, two-argument atan.
    acc += pow(tan(time), 2.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a sine, cosine or tangent and nothing clamps it (the result is undefined for x < 0); to square it, write x * x"
    acc += pow(asin(n.x), 3.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a sine, cosine or tangent and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(sinh(n.x), 3.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a sine, cosine or tangent and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(atan(n.y, n.x), 3.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a sine, cosine or tangent and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    // Directions: cross, refract and faceforward, whole or one component.
    acc += pow(cross(n, l), vec3(2.0)).x; // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a direction vector and nothing clamps it (the result is undefined for x < 0); to square it, write x * x"
    acc += pow(refract(-v, n, eta).y, 3.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a direction vector and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(faceforward(n, -v, n).z, 4.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a direction vector and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    // Dot products: Blinn-Phong's halfway term, a quotient, a mix, a constructor, a negation.
    acc += pow(dot(n, normalize(l + v)), shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(dot(v, r) / 2.0, shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(mix(dot(n, l), 0.2, blend), shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(vec3(dot(n, l)), vec3(2.2)).x; // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(-dot(n, l), shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a negation and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(dot(v, r), 2.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); to square it, write x * x"
    float c = cos(time);
    acc += pow(c, 2.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is 'c' (a sine, cosine or tangent) and nothing clamps it (the result is undefined for x < 0); to square it, write x * x"
    // A macro's pow() is reported where the macro is used.
    acc += SPEC(v, r, shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    // An array element assigned a dot product.
    float terms[2];
    terms[0] = dot(v, r);
    terms[1] = 0.0;
    acc += pow(terms[0], shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    // Offsets smaller than what they shift: 2 * dot + 1 and r.z + 0.5 still reach below zero.
    acc += pow(dot(n, l) * 2.0 + 1.0, shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(r.z + 0.5, 2.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a direction vector and nothing clamps it (the result is undefined for x < 0); to square it, write x * x"
    // Guards that do not bound the base from below.
    float spec = dot(v, r);
    if (time > 0.0) acc += pow(spec, shininess); // EXPECT: warning@:28 pow-unclamped-base "pow() base may be negative: it is 'spec' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    if (spec < 0.5) acc += pow(spec, 8.0); // EXPECT: warning@:28 pow-unclamped-base "pow() base may be negative: it is 'spec' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += time > 0.0 ? pow(spec, shininess) : 0.0; // EXPECT: warning@:25 pow-unclamped-base "pow() base may be negative: it is 'spec' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    FragColor = vec4(vec3(acc), 1.0);
}
