#version 300 es
// OpenGL ES 3.00: mediump makes exact equality even less likely to hold.
precision mediump float;
in vec2 vUV;
out vec4 fragColor;
void main()
{
    float r = length(vUV - 0.5);
    fragColor = vec4(r == 0.5 ? 1.0 : 0.0, fract(vUV.x * 4.0) != 0.0 ? 1.0 : 0.0, 0.0, 1.0); // EXPECT: note@:24 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5", note@:63 float-equality "floating-point comparison with '!=' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
}
