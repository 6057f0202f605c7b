#version 330 core
// An unbounded loop in a vertex shader: every vertex spins.
layout(location = 0) in vec3 aPos;

void main()
{
    vec3 p = aPos;
    while (true) { p *= 0.99; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    gl_Position = vec4(p, 1.0);
}
