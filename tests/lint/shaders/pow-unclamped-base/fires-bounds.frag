#version 330 core
// Bounds that do not keep the base above zero: max() or clamp() at a negative bound, a sine
// offset too little, a tangent offset (it is unbounded), and a member of a local struct
// assigned a dot product.
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform float time;
uniform float shininess;
uniform float lo;
out vec4 FragColor;

struct Terms { float diff; float spec; };

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    float acc = 0.0;
    acc += pow(clamp(dot(n, l), -1.0, 1.0), shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product whose max() or clamp() has a negative lower bound (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(max(dot(n, l), -1.0), shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product whose max() or clamp() has a negative lower bound (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    acc += pow(max(-0.5, dot(n, l)), shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a dot product whose max() or clamp() has a negative lower bound (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    float s = max(dot(n, l), -0.2);
    acc += pow(s, 2.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is 's' (a dot product whose max() or clamp() has a negative lower bound) (the result is undefined for x < 0); to square it, write x * x"
    // A bound the application sets: not judged.
    acc += pow(max(dot(n, l), lo), shininess);
    acc += pow(0.25 + 0.5 * sin(time), 2.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a sine, cosine or tangent and nothing clamps it (the result is undefined for x < 0); to square it, write x * x"
    acc += pow(tan(time) * 0.5 + 0.5, 2.0); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is a sine, cosine or tangent and nothing clamps it (the result is undefined for x < 0); to square it, write x * x"
    Terms t;
    t.diff = max(dot(n, l), 0.0);
    t.spec = dot(n, l);
    acc += pow(t.spec, shininess); // EXPECT: warning@:12 pow-unclamped-base "pow() base may be negative: it is 't.spec' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
    FragColor = vec4(vec3(acc + t.diff), 1.0);
}
