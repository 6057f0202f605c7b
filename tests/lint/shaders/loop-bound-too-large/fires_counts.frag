#version 330 core
// Iteration counts from the counter's start, step and bound: count-down loops, <= and >=
// (one more), steps that do not divide the range (rounded up), steps in the body, and what
// llvmpipe counts in all: nested loops multiply, loops one after another add up.
out vec4 FragColor;
uniform float step_;

float count_down_int() {
    float x = 0.0;
    for (int i = 100000; i > 0; --i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float count_down_float() {
    // 1.0 / 0.00001 steps down to 0.
    float x = 0.0;
    for (float t = 1.0; t > 0.0; t -= 0.00001) { x += t; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float less_or_equal_limit() {
    // 0 ... 65535: one more than llvmpipe runs.
    float x = 0.0;
    for (int i = 0; i <= 65535; ++i) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 65536 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float greater_or_equal_zero() {
    float x = 0.0;
    for (int i = 70000; i >= 0; i--) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 70001 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float step_rounded_up() {
    // 0, 3, ..., 200001: ceil(200002 / 3).
    float x = 0.0;
    for (int i = 0; i < 200002; i += 3) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 66668 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float while_step_in_body() {
    float x = 0.0;
    int n = 0;
    while (n < 100000) { x += step_; n += 1; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float do_while_step_in_body() {
    float x = 0.0;
    int k = 0;
    do { x += step_; k += 1; } while (k < 70000); // EXPECT: warning@:5 loop-bound-too-large "loop may run 70000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float start_assigned_before() {
    float x = 0.0;
    int i;
    i = -50000;
    for (; i < 50000; i = i + 1) { x += step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 100000 iterations: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
float nested_256_by_256() {
    // 256 x (256 + 1) inner passes and 256 outer ones.
    float x = 0.0;
    for (int i = 0; i < 256; ++i) // EXPECT: warning@:5 loop-bound-too-large "loop may run 256 iterations, 66048 passes with the loops inside it: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535 loop passes in an invocation, so the result differs from a GPU's there (Mesa 25's does not stop)"
        for (int j = 0; j < 256; ++j) x += step_;
    return x;
}
float nested_not_unrolled() {
    // An inner loop of 33 is not unrolled: 2000 x (33 + 1) + 2000 passes.
    float x = 0.0;
    for (int i = 0; i < 2000; ++i) // EXPECT: warning@:5 loop-bound-too-large "loop may run 2000 iterations, 70000 passes with the loops inside it: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535 loop passes in an invocation, so the result differs from a GPU's there (Mesa 25's does not stop)"
        for (int j = 0; j < 33; ++j) x += step_;
    return x;
}
float one_after_another() {
    // 40001 passes, then 40000 more: the second loop stops after 25534 on llvmpipe.
    float x = 0.0;
    for (int i = 0; i < 40000; ++i) { x += step_; }
    for (int i = 0; i < 40000; ++i) { x -= step_; } // EXPECT: warning@:5 loop-bound-too-large "loop may run 40000 iterations, 80001 passes with the loops before it: llvmpipe of Mesa 22 (Debian 12) silently stops after 65535 loop passes in an invocation, so the result differs from a GPU's there (Mesa 25's does not stop)"
    return x;
}
void main()
{
    FragColor = vec4(count_down_int() + count_down_float() + less_or_equal_limit() + greater_or_equal_zero() +
                     step_rounded_up() + while_step_in_body() + do_while_step_in_body() + start_assigned_before() +
                     nested_256_by_256() + nested_not_unrolled() + one_after_another());
}
