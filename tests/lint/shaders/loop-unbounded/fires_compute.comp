#version 430
// An unbounded loop in a compute shader.
layout(local_size_x = 8) in;
layout(std430, binding = 0) buffer Data { float values[]; };

void main()
{
    float acc = 0.0;
    for (uint i = 0u; ; i += 1u) { acc += values[i % 64u]; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    values[gl_GlobalInvocationID.x] = acc;
}
