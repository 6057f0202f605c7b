#version 330 core
// A break leaves only its own innermost loop or switch: one inside an inner loop or a switch
// is no way out of the outer loop. And conditions that are true whatever the uniform says.
out vec4 FragColor;
uniform float speed;
uniform int mode;
uniform int count;

float break_in_inner_loop() {
    float x = 0.0;
    for (;;) { // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang (its break leaves only an inner loop or switch)"
        for (int i = 0; i < 4; ++i) {
            x += speed;
            if (x > 2.0) break;
        }
    }
    return x;
}
float break_in_switch() {
    float x = 0.0;
    while (true) { // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang (its break leaves only an inner loop or switch)"
        switch (mode) {
        case 0: x += 1.0; break;
        default: x += speed; break;
        }
    }
    return x;
}
float break_in_inner_while() {
    float x = 0.0;
    do { // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang (its break leaves only an inner loop or switch)"
        while (x < 10.0) { x += speed; if (speed < 0.0) break; }
    } while (true);
    return x;
}
float or_true() {
    float x = 0.0;
    while (count > 0 || true) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
float true_or() {
    float x = 0.0;
    for (int i = 0; true || i < count; ++i) { x += speed; } // EXPECT: warning@:5 loop-unbounded "loop has no bound and nothing breaks out of it: llvmpipe stops after 65535 iterations, GPUs hang"
    return x;
}
void main()
{
    FragColor = vec4(break_in_inner_loop() + break_in_switch() + break_in_inner_while() + or_true() + true_or());
}
