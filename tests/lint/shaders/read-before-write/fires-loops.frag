#version 330 core
// Reads in loops that the first iteration does reach, or that no later write covers, and an
// inout argument that the callee reads before anything wrote it.
in vec2 uv;
out vec4 FragColor;
uniform int count;

void add_one(inout float x) { x += 1.0; }
float scaled(inout float x, float k) { return x * k; }

// i >= 0 holds on the first iteration too.
float true_on_first() {
    float s = 0.0;
    float prev;
    for (int i = 0; i < 4; ++i) {
        if (i >= 0) s += prev; // EXPECT: warning@:26 read-before-write "'prev' is read before anything is written to it: its value is undefined"
        prev = uv.x;
    }
    return s;
}
// Skipped on the first iteration, but nothing in the body writes it.
float never_written() {
    float s = 0.0;
    float prev;
    for (int i = 0; i < count; ++i)
        if (i > 0) s += prev; // EXPECT: warning@:25 read-before-write "'prev' is read before anything is written to it: its value is undefined"
    return s;
}
// The test is on something else than the counter.
float other_condition() {
    float s = 0.0;
    float prev;
    for (int i = 0; i < 4; ++i) {
        if (s > 0.0) s += prev; // EXPECT: warning@:27 read-before-write "'prev' is read before anything is written to it: its value is undefined"
        prev = uv.y;
        s += 1.0;
    }
    return s;
}
// The else branch of a test that is false on the first iteration runs on it.
float else_of_skip() {
    float s = 0.0;
    float prev;
    for (int i = 0; i < 4; ++i) {
        if (i > 0) s += 1.0;
        else s += prev; // EXPECT: warning@:19 read-before-write "'prev' is read before anything is written to it: its value is undefined"
        prev = uv.x;
    }
    return s;
}
// The second choice of a ?: whose test is false on the first iteration is taken on it.
float ternary_second_choice() {
    float s = 0.0;
    float last;
    for (int i = 0; i < 4; ++i) {
        s += i > 0 ? 1.0 : last; // EXPECT: warning@:28 read-before-write "'last' is read before anything is written to it: its value is undefined"
        last = uv.y;
    }
    return s;
}
// An inout argument carries the undefined value into a callee that reads it.
float inout_read() {
    float x;
    add_one(x); // EXPECT: warning@:13 read-before-write "'x' is read before anything is written to it (add_one() reads its inout parameter 'x'): its value is undefined"
    float y;
    return scaled(y, 2.0) + x; // EXPECT: warning@:19 read-before-write "'y' is read before anything is written to it (scaled() reads its inout parameter 'x'): its value is undefined"
}

void main()
{
    FragColor = vec4(true_on_first() + never_written() + other_condition() + else_of_skip() + ternary_second_choice() +
                     inout_read());
}
