#version 330 core
// Reads in a loop body that the first iteration skips, of a variable the body writes after
// them: every iteration that reads it follows one that wrote it. No finding.
in vec2 uv;
out vec4 FragColor;
uniform int count;

void add_one(inout float x) { x += 1.0; }
void reset(inout float x) { x = 0.0; }  // writes before it reads: the value passed in is unused

// The previous sample, kept for the next iteration.
float previous_sample() {
    float s = 0.0;
    float prev;
    for (int i = 0; i < 4; ++i) {
        float h = uv.x * float(i);
        if (i > 0) s += h - prev;
        prev = h;
    }
    return s;
}
// The same with the test written other ways: i != 0, 0 < i, i >= 1, i == 0 ... else.
float other_tests() {
    float s = 0.0;
    float a, b, c, d;
    for (int i = 0; i < count; i++) {
        if (i != 0) s += a;
        if (0 < i) s += b;
        if (i >= 1 && s > 0.0) s += c;
        if (i == 0) s += 1.0;
        else s += d;
        a = uv.x; b = uv.y; c = s; d = a * b;
    }
    return s;
}
// A loop that counts down from a start that is not a constant, and a ?: on the counter.
float counting_down(int n) {
    float s = 0.0;
    float last;
    for (int i = n; i >= 0; --i) {
        s += i < n ? last : 0.0;
        last = float(i) * uv.x;
    }
    return s;
}
// A counter declared before the loop and set in its init.
float counter_set_in_init() {
    int i;
    float s = 0.0, prev;
    for (i = 0; i < 8; i += 2) {
        if (i > 0) s += prev;
        prev = uv.y;
    }
    return s;
}
// An inout argument whose callee writes it before it reads it.
float written_by_inout() {
    float x;
    reset(x);
    add_one(x);
    return x;
}

void main()
{
    FragColor = vec4(previous_sample() + other_tests() + counting_down(count) + counter_set_in_init() +
                     written_by_inout());
}
