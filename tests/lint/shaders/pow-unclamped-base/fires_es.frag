#version 300 es
// OpenGL ES 3.00: a rim light from an unclamped dot product in a local.
precision mediump float;
in vec3 vNormal;
in vec3 vView;
uniform float rimPower;
out vec4 fragColor;
void main()
{
    float rim = 1.0 + dot(normalize(vNormal), normalize(vView)) * 1.5;
    fragColor = vec4(vec3(pow(rim, rimPower)), 1.0); // EXPECT: warning@:27 pow-unclamped-base "pow() base may be negative: it is 'rim' (a dot product) and nothing clamps it (the result is undefined for x < 0); clamp it, e.g. pow(max(x, 0.0), y)"
}
