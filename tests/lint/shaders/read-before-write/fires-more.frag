#version 400 core
// More locals and out parameters read before anything writes them: every statement and
// expression form a read can hide in, one function a case.
#define TWICE(x) ((x) * 2.0)
in vec3 Normal;
in vec2 uv;
out vec4 FragColor;
uniform sampler2D tex;

struct Light { vec3 color; float power; };
float use(float x) { return x; }
float shade(Light L) { return L.power; }

// Out parameters: tested before set, updated through a swizzle, returned unset.
void out_tested(out float r) {
    if (r > 0.0) r = 1.0; else r = 0.0; // EXPECT: warning@:9 read-before-write "'r' is read before anything is written to it: its value is undefined"
}
void out_swizzle_update(out vec3 c) {
    c.x += 1.0; // EXPECT: warning@:5 read-before-write "'c' is read before anything is written to it: its value is undefined"
    c = vec3(1.0);
}
float out_returned(out float r) {
    return r; // EXPECT: warning@:12 read-before-write "'r' is read before anything is written to it: its value is undefined"
}
float pre_increment() {
    int n;
    ++n; // EXPECT: warning@:7 read-before-write "'n' is read before anything is written to it: its value is undefined"
    return float(n);
}
float for_condition() {
    int n;
    float s = 0.0;
    for (int i = 0; i < n; ++i) s += 1.0; // EXPECT: warning@:25 read-before-write "'n' is read before anything is written to it: its value is undefined"
    return s;
}
float for_init() {
    float start;
    float s = 0.0;
    for (float t = start; t < 1.0; t += 0.25) s += t; // EXPECT: warning@:20 read-before-write "'start' is read before anything is written to it: its value is undefined"
    return s;
}
float user_function_argument() {
    float x;
    return use(x); // EXPECT: warning@:16 read-before-write "'x' is read before anything is written to it: its value is undefined"
}
float struct_argument() {
    Light L;
    return shade(L); // EXPECT: warning@:18 read-before-write "'L' is read before anything is written to it: its value is undefined"
}
float builtin_argument() {
    float t;
    return mix(0.0, 1.0, t); // EXPECT: warning@:26 read-before-write "'t' is read before anything is written to it: its value is undefined"
}
float matrix_product() {
    mat3 m;
    vec3 v = m * Normal; // EXPECT: warning@:14 read-before-write "'m' is read before anything is written to it: its value is undefined"
    return v.x;
}
float array_summed_in_loop() {
    float w[3];
    float s = 0.0;
    for (int i = 0; i < 3; ++i) s += w[i]; // EXPECT: warning@:38 read-before-write "'w' is read before anything is written to it: its value is undefined"
    return s;
}
float blur_accumulator() {
    vec4 acc;
    for (int i = 0; i < 4; ++i) acc += texture(tex, uv + float(i) * 0.01); // EXPECT: warning@:33 read-before-write "'acc' is read before anything is written to it: its value is undefined"
    return acc.r;
}
float bitwise_or_assign() {
    int bits;
    bits |= 1; // EXPECT: warning@:5 read-before-write "'bits' is read before anything is written to it: its value is undefined"
    return float(bits);
}
float shift_assign() {
    uint mask;
    mask <<= 2u; // EXPECT: warning@:5 read-before-write "'mask' is read before anything is written to it: its value is undefined"
    return float(mask);
}
float index_of_write_target() {
    float a[2];
    int i;
    a[i] = 1.0; // EXPECT: warning@:7 read-before-write "'i' is read before anything is written to it: its value is undefined"
    return a[0];
}
float nested_block() {
    float t;
    {
        float u = t; // EXPECT: warning@:19 read-before-write "'t' is read before anything is written to it: its value is undefined"
        return u;
    }
}
float shadowing_inner() {
    float x = 1.0;
    float y;
    {
        float x;  // a new variable: the outer x's value does not reach it
        y = x; // EXPECT: warning@:13 read-before-write "'x' is read before anything is written to it: its value is undefined"
    }
    return y + x;
}
float first_declarator() {
    float b;
    float a = b + 1.0, c = 2.0; // EXPECT: warning@:15 read-before-write "'b' is read before anything is written to it: its value is undefined"
    return a + c;
}
float discard_condition() {
    float alpha;
    if (alpha < 0.5) discard; // EXPECT: warning@:9 read-before-write "'alpha' is read before anything is written to it: its value is undefined"
    return 1.0;
}
float bool_condition() {
    bool lit;
    return lit ? 1.0 : 0.0; // EXPECT: warning@:12 read-before-write "'lit' is read before anything is written to it: its value is undefined"
}
float macro_argument() {
    float z;
    return TWICE(z); // EXPECT: warning@:12 read-before-write "'z' is read before anything is written to it: its value is undefined"
}
float negated() {
    float x;
    return -x; // EXPECT: warning@:13 read-before-write "'x' is read before anything is written to it: its value is undefined"
}

void main()
{
    float r1;
    vec3 c;
    float r3;
    out_tested(r1);
    out_swizzle_update(c);
    float q = out_returned(r3);
    FragColor = vec4(r1 + c.x + q + pre_increment() + for_condition() + for_init() + user_function_argument() +
                     struct_argument() + builtin_argument() + matrix_product() + array_summed_in_loop() +
                     blur_accumulator() + bitwise_or_assign() + shift_assign() + index_of_write_target() +
                     nested_block() + shadowing_inner() + first_declarator() + discard_condition() + bool_condition() +
                     macro_argument() + negated());
}
