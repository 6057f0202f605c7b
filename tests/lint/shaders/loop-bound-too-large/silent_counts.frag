#version 330 core
// Loops whose count is small once the start and the step are known, loops whose count is not
// known (the rule says nothing then), and totals llvmpipe runs in full (measured on Debian 12).
out vec4 FragColor;
uniform float step_;
uniform float s;
uniform int first;
uniform bool flag;

float start_near_bound() {
    // 99990 ... 99999: 10 iterations.
    float x = 0.0;
    for (int i = 99990; i < 100000; ++i) { x += step_; }
    return x;
}
float while_large_step() {
    // n += 100: 1000 iterations.
    float x = 0.0;
    int n = 0;
    while (n < 100000) { x += step_; n += 100; }
    return x;
}
float doubling() {
    // y *= 2.0: about 20 iterations, not a constant step.
    float y = s;
    while (y < 1e6) { y *= 2.0; }
    return y;
}
float unknown_start() {
    float x = 0.0;
    int m = first;
    while (m < 100000) { x += step_; m++; }
    return x;
}
float conditional_step() {
    float x = 0.0;
    int n = 0;
    while (n < 100000) { x += step_; if (flag) n++; }
    return x;
}
float continue_skips_step() {
    float x = 0.0;
    int n = 0;
    while (n < 100000) { x += step_; if (x > 10.0) continue; n += 1; }
    return x;
}
float infinite_bound() {
    float x = 0.0;
    for (float t = 0.0; t < 1.0 / 0.0; t += 1.0) { x += t; } // EXPECT: warning@:29 constant-nan-inf "constant expression folds to infinity: undefined behaviour (division by zero, pow/sqrt/log/inversesqrt/asin/acos/atanh of an invalid argument or normalize of a zero vector)"
    return x;
}
float nested_unrolled() {
    // A constant inner loop of 32 is unrolled: 2001 passes in all.
    float x = 0.0;
    for (int i = 0; i < 2000; ++i)
        for (int j = 0; j < 32; ++j) x += step_;
    return x;
}
float nested_254_by_256() {
    // 254 x 258 = 65532 passes: the last inner iteration still runs.
    float x = 0.0;
    for (int i = 0; i < 254; ++i)
        for (int j = 0; j < 256; ++j) x += step_;
    return x;
}
float one_after_another() {
    // 40001 + 25534 = 65535 passes: both loops finish.
    float x = 0.0;
    for (int i = 0; i < 40000; ++i) { x += step_; }
    for (int i = 0; i < 25534; ++i) { x -= step_; }
    return x;
}
void main()
{
    FragColor = vec4(start_near_bound() + while_large_step() + doubling() + unknown_start() + conditional_step() +
                     continue_skips_step() + infinite_bound() + nested_unrolled() + nested_254_by_256() +
                     one_after_another());
}
