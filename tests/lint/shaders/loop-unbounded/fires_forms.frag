#version 330 core
// More loops nothing ends: other counter types, other constant-true conditions, loops in
// helpers, nested loops, loops whose body only continues.
out vec4 FragColor;
uniform float speed;
uniform int mode;
const int kLayers = 3;
#define SAMPLES 4

float float_counter_no_condition() {
    float x = 0.0;
    for (float t = 0.0; ; t += 0.1) { x += t; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float uint_counter_no_condition() {
    float x = 0.0;
    for (uint i = 0u; ; ++i) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float negated_false() {
    float x = 0.0;
    while (!false) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float conjunction_of_constants() {
    float x = 0.0;
    while (true && true) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float const_int_compared() {
    // kLayers never changes, so "kLayers > 0" is true on every iteration.
    float x = 0.0;
    while (kLayers > 0) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float define_compared() {
    float x = 0.0;
    while (SAMPLES != 0) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float do_while_constant_comparison() {
    float x = 0.0;
    do { x += speed; } while (1 < 2); // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float for_with_true_condition() {
    float x = 0.0;
    for (; true; ) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float for_with_counter_and_true() {
    float x = 0.0;
    for (int i = 0; true; ++i) { x += float(i); } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float bool_constructor() {
    float x = 0.0;
    while (bool(1)) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float unsigned_comparison() {
    float x = 0.0;
    while (1u > 0u) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float float_comparison() {
    float x = 0.0;
    while (3.0 > 2.0) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float body_without_braces() {
    float x = 0.0;
    for (;;) x += speed; // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float only_continue() {
    // continue starts the next iteration; it ends nothing.
    float x = 0.0;
    while (true) { x += speed; continue; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float bounded_inner_loop_is_no_exit() {
    // The inner loop ends; the outer one still has nothing that leaves it.
    float x = 0.0;
    while (true) { // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
        for (int i = 0; i < 4; ++i) { x += speed; }
    }
    return x;
}
float both_nested_loops_unbounded() {
    float x = 0.0;
    while (true) { for (;;) { x += speed; } } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang", warning@:20 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float loop_in_switch_case() {
    // The switch's break comes after the loop, outside it.
    float x = 0.0;
    switch (mode) {
    case 0:
        while (true) { x += speed; } // EXPECT: warning@:9 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
        break;
    default:
        x = 2.0;
    }
    return x;
}
float return_after_loop_is_no_exit() {
    // The return is after the loop, so nothing in the body leaves it.
    float x = 0.0;
    do { x *= 0.5; } while (true); // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    if (x > 1.0) return x;
    return 0.0;
}
void out_parameter(out float result) {
    result = 0.0;
    for (;;) { result += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
}
void main()
{
    float r;
    out_parameter(r);
    FragColor = vec4(float_counter_no_condition() + uint_counter_no_condition() + negated_false() +
                     conjunction_of_constants() + const_int_compared() + define_compared() +
                     do_while_constant_comparison() + for_with_true_condition() + for_with_counter_and_true() +
                     bool_constructor() + unsigned_comparison() + float_comparison() + body_without_braces() +
                     only_continue() + bounded_inner_loop_is_no_exit() + both_nested_loops_unbounded() +
                     loop_in_switch_case() + return_after_loop_is_no_exit() + r);
}
