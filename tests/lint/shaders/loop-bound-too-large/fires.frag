#version 330 core
// Constant bounds above llvmpipe's 65535 iterations.
out vec4 FragColor;
uniform float step_;

void main()
{
    float x = 0.0;
    for (int i = 0; i < 100000; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    for (int i = 0; i <= 70000; i++) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 70001 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535"
    for (int i = 0; i > -200000; --i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 200000 iterations"
    for (int i = 0; i < 300000; i += 2) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 150000 iterations"
    for (int i = 0; i != 80000; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 80000 iterations"
    const int kMany = 1 << 17;
    for (int i = 0; i < kMany; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 131072 iterations"
    for (uint i = 0u; i < 100000u; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations"
    int j = 0;
    while (j < 99999) { x += step_; j++; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 99999 iterations"
    for (float f = 0.0; f < 100000.0; f += 1.0) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations"
    for (int i = 0; 100000 > i; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations"
    FragColor = vec4(x);
}
