#version 330 core
// More constant bounds above llvmpipe's 65535 iterations: #defines, const ints, folded
// expressions, other loop forms, other steps, loops in helpers and nested loops.
out vec4 FragColor;
uniform float step_;
uniform float threshold;
#define N 100000
#define STEP 4
const int kSide = 256;
const uint kTexels = 70000u;

float from_define() {
    float x = 0.0;
    for (int i = 0; i < N; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float const_product() {
    // 256 * 256 is one more than llvmpipe runs.
    float x = 0.0;
    for (int i = 0; i < kSide * kSide; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 65536 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float shifted_literal() {
    float x = 0.0;
    for (int i = 0; i < 1 << 16; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 65536 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float just_over_the_limit() {
    float x = 0.0;
    for (int i = 0; i < 65536; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 65536 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float const_uint() {
    float x = 0.0;
    for (uint i = 0u; i < kTexels; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 70000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float do_while_pre_increment() {
    float x = 0.0;
    int j = 0;
    do { x += step_; } while (++j < N); // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float while_post_increment() {
    float x = 0.0;
    int k = 0;
    while (k++ < N) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float define_step() {
    // 400000 / 4
    float x = 0.0;
    for (int i = 0; i < N * STEP; i += STEP) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float define_step_too_small() {
    float x = 0.0;
    for (int i = 0; i < 1000000; i += STEP) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 250000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float step_of_two() {
    float x = 0.0;
    for (int i = 0; i < 140000; i += 2) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 70000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float step_of_three() {
    // 200000 / 3 = 66666.7: 66667 iterations (0, 3, ..., 199998).
    float x = 0.0;
    for (int i = 0; i < 200000; i += 3) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 66667 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float float_constructor_bound() {
    float x = 0.0;
    for (int i = 0; i < int(1e5); ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float small_float_step() {
    // 1000 / 2^-7, exact in float: 128000 iterations.
    float x = 0.0;
    for (float t = 0.0; t < 1000.0; t += 0.0078125) { x += t; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 128000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float counting_down_to_negative() {
    // 0, -1, ..., -99999
    float x = 0.0;
    for (int i = 0; i > -N; i -= 1) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float hex_bound() {
    float x = 0.0;
    for (int i = 0; i < 0xFFFFF; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 1048575 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float max_of_constants() {
    float x = 0.0;
    for (int i = 0; i < max(N, 2); ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float converted_counter() {
    float x = 0.0;
    for (int i = 0; float(i) < 1e5; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float early_exit_may_not_come() {
    // The break depends on data: when it never comes, the loop runs all 100000.
    float x = 0.0;
    for (int i = 0; i < N; ++i) { // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
        x += step_;
        if (x > threshold) break;
    }
    return x;
}
float nested_outer() {
    float x = 0.0;
    for (int i = 0; i < N; i++) // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
        for (int m = 0; m < 4; ++m) x += step_;
    return x;
}
float nested_inner() {
    float x = 0.0;
    for (int i = 0; i < 4; i++) for (int m = 0; m < N; ++m) { x += step_; } // EXPECT: warning@:33 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float full_uint_range() {
    float x = 0.0;
    for (uint i = 0u; i < 0xFFFFFFFFu; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 4294967295 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
void main()
{
    FragColor = vec4(from_define() + const_product() + shifted_literal() + just_over_the_limit() + const_uint() +
                     do_while_pre_increment() + while_post_increment() + define_step() + define_step_too_small() +
                     step_of_two() + step_of_three() + float_constructor_bound() + small_float_step() +
                     counting_down_to_negative() + hex_bound() + max_of_constants() + converted_counter() +
                     early_exit_may_not_come() + nested_outer() + nested_inner() + full_uint_range());
}
