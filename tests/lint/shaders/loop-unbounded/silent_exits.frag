#version 330 core
// Loops with a way out, or with a condition that can turn false: no finding.
out vec4 FragColor;
uniform float speed;
uniform int count;
uniform int mode;
const bool kDebugLoop = false;
#define SPIN_FOREVER 0

// Ray-march style: a constant bound and an early exit.
float march() {
    float t = 0.0;
    for (int i = 0; i < 64; ++i) {
        float d = 1.0 - t * speed;
        if (d < 0.001) break;
        t += d;
    }
    return t;
}
// The way out is in an else branch.
float break_in_else() {
    float x = 1.0;
    while (true) {
        if (x > 0.1) x *= 0.5;
        else break;
    }
    return x;
}
// do-while(true) with a break: a common "run at least once" idiom.
float do_true_with_break() {
    float x = 0.0;
    do {
        x += speed;
        if (x > 4.0) break;
    } while (true);
    return x;
}
// return from a switch case inside the loop leaves the loop too.
float return_in_switch_case() {
    float x = 0.0;
    for (;;) {
        switch (mode) {
        case 0: return x;
        default: x += 1.0;
        }
        if (x > 8.0) return x;
    }
}
// A uniform condition can be false.
float uniform_condition() {
    float x = 0.0;
    int n = count;
    while (n > 0) { x += speed; n--; }
    return x;
}
// A const false flag: the body never runs.
float const_false_flag() {
    float x = 0.0;
    while (kDebugLoop) { x += 1.0; }
    return x;
}
// A #define that expands to a false comparison.
float define_false() {
    float x = 0.0;
    while (SPIN_FOREVER != 0) { x += 1.0; }
    return x;
}
// The counter is advanced in the body, the condition is still there.
float step_in_body() {
    float x = 0.0;
    for (int i = 0; i < 8; ) { x += speed; i += 2; }
    return x;
}
// A float accumulator that reaches its bound.
float float_condition() {
    float t = 0.0;
    while (t < 1.0) { t += 0.125; }
    return t;
}
// Both loops of a nested pair have bounds.
float nested_bounded() {
    float x = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) x += speed;
    return x;
}
// The outer loop breaks; an inner bounded loop is fine too.
float outer_breaks() {
    float x = 0.0;
    for (;;) {
        for (int i = 0; i < 3; ++i) x += speed;
        if (x > 5.0) break;
    }
    return x;
}
// A search loop that returns what it finds.
int find_first(int target) {
    for (int i = 0; ; ++i) {
        if (i == target) return i;
    }
}

void main()
{
    float x = march() + break_in_else() + do_true_with_break() + return_in_switch_case() + uniform_condition() +
              const_false_flag() + define_false() + step_in_body() + float_condition() + nested_bounded() +
              outer_breaks() + float(find_first(count));
    // discard ends the invocation, so it leaves the loop.
    while (true) {
        x -= speed;
        if (x < 0.0) discard;
    }
    FragColor = vec4(x);
}
