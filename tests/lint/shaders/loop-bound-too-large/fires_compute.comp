#version 430
// A too-long loop in a compute shader.
layout(local_size_x = 8) in;
layout(std430, binding = 0) buffer Data { float values[]; };

void main()
{
    float acc = 0.0;
    for (uint i = 0u; i < 200000u; ++i) { acc += values[i % 64u]; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 200000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    values[gl_GlobalInvocationID.x] = acc;
}
