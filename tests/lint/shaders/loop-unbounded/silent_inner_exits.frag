#version 330 core
// Ways out of an outer loop from inside an inner loop or a switch: return and discard leave
// every loop; a break directly in the loop (or in an if) leaves it. No finding.
out vec4 FragColor;
uniform float speed;
uniform int mode;
uniform int count;

float return_in_inner_loop() {
    float x = 0.0;
    for (;;) {
        for (int i = 0; i < 4; ++i) {
            x += speed;
            if (x > 2.0) return x;
        }
    }
}
float break_after_inner_loop() {
    float x = 0.0;
    while (true) {
        for (int i = 0; i < 4; ++i) x += speed;
        if (x > 8.0) break;
    }
    return x;
}
float return_in_switch_in_inner_loop() {
    float x = 0.0;
    while (true) {
        for (int i = 0; i < count; ++i) {
            switch (mode) {
            case 0: return x;
            default: x += speed;
            }
        }
    }
}
// Conditions that can turn false: `&& true` and `|| false` leave the test to the variable.
float and_true() {
    float x = 0.0;
    int n = count;
    while (n > 0 && true) { x += speed; n--; }
    return x;
}
float or_false() {
    float x = 0.0;
    int n = count;
    while (n > 0 || false) { x += speed; n--; }
    return x;
}

void main()
{
    float x = return_in_inner_loop() + break_after_inner_loop() + return_in_switch_in_inner_loop() + and_true() +
              or_false();
    while (true) {
        switch (mode) {
        case 1: discard;
        default: x -= speed;
        }
    }
    FragColor = vec4(x);
}
