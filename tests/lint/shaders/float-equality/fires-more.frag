#version 400 core
// More == and != on computed floating-point values: built-ins, doubles, vectors, arrays,
// macros, helper functions and loop counters turned into floats.
#define IS_ZERO(x) ((x) == 0.0)
in vec3 Normal;
in vec2 uv;
uniform float width;
layout(std140) uniform Params { float scale; float bias; } params;
out vec4 FragColor;

bool unit_product(float a, float b) { return a * b == 1.0; } // EXPECT: note@:52 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"

void main()
{
    vec3 c = vec3(0.0);
    float a = uv.x, b = uv.y;
    if (a / b != 0.5) c.r += 0.01; // EXPECT: note@:15 float-equality "floating-point comparison with '!=' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (distance(Normal, vec3(1.0)) == 0.0) c.r += 0.02; // EXPECT: note@:37 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (mod(a * 10.0, 2.0) == 1.0) c.r += 0.03; // EXPECT: note@:28 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (smoothstep(0.0, 1.0, a) == 1.0) c.r += 0.04; // EXPECT: note@:33 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    double twice = double(a) * 2.0LF;
    if (twice == 1.0LF) c.r += 0.05; // EXPECT: note@:15 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (cross(Normal, vec3(0.0, 1.0, 0.0)) != vec3(0.0)) c.r += 0.06; // EXPECT: note@:44 float-equality "floating-point comparison with '!=' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    float scaled[2] = float[](a * 2.0, 1.0);
    if (scaled[0] == 2.0) c.r += 0.07; // EXPECT: note@:19 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (a * 2.0 == 1) c.r += 0.08; // EXPECT: note@:17 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    float k = (a + b == 1.0) ? 1.0 : 0.0; // EXPECT: note@:22 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (a * 2.0 == b * 3.0) c.r += 0.09; // EXPECT: note@:17 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (a > 0.0 && a * 2.0 == 1.0) c.g += 0.01; // EXPECT: note@:28 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (exp(a) == 1.0) c.g += 0.02; // EXPECT: note@:16 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (IS_ZERO(a * b - 0.25)) c.g += 0.03; // EXPECT: note@:9 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (gl_FragCoord.x / width == 0.5) c.g += 0.04; // EXPECT: note@:32 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if ((Normal * 2.0).x == 0.0) c.g += 0.06; // EXPECT: note@:26 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (dFdx(a) == 0.0) c.g += 0.07; // EXPECT: note@:17 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (atan(b, a) == 0.0) c.g += 0.08; // EXPECT: note@:20 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    for (int i = 0; i < 8; ++i)
        if (float(i) * 0.1 == 0.3) c.b += 0.01; // EXPECT: note@:28 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (mix(a, b, 0.5) != a) c.b += 0.02; // EXPECT: note@:24 float-equality "floating-point comparison with '!=' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (-(a * 2.0) == 1.0) c.b += 0.03; // EXPECT: note@:20 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (vec2(a * 2.0, 1.0) == vec2(1.0)) c.b += 0.04; // EXPECT: note@:28 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (params.scale * 2.0 == params.bias) c.b += 0.05; // EXPECT: note@:28 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (inversesqrt(a) == 1.0) c.b += 0.06; // EXPECT: note@:24 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    FragColor = vec4(c + vec3(k + float(unit_product(a, b))), 1.0);
}
