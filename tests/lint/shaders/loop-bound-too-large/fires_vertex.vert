#version 330 core
// A too-long loop in a vertex shader.
layout(location = 0) in vec3 aPos;

void main()
{
    vec3 p = aPos;
    for (int i = 0; i < 100000; ++i) { p *= 0.999; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    gl_Position = vec4(p, 1.0);
}
