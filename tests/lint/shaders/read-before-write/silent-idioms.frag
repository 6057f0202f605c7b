#version 400 core
// More writes that come before every read: out arguments of built-ins, loops that write
// first, constructors, chained assignments. No finding.
in vec2 uv;
out vec4 FragColor;
uniform uint seed;
uniform bool useBase;

struct Light { vec3 color; float power; };
void split(float v, out float whole, out float part) { part = modf(v, whole); }

// frexp, uaddCarry and umulExtended write their out arguments.
float builtin_out_arguments() {
    int e;
    float m = frexp(uv.x + 1.0, e);
    uint carry;
    uint sum = uaddCarry(seed, 7u, carry);
    uint hi, lo;
    umulExtended(seed, 3u, hi, lo);
    return m + float(e) + float(sum + carry + hi + lo);
}
// A user function with two out parameters writes both.
float two_out_parameters() {
    float w, p;
    split(uv.x * 4.0, w, p);
    return w + p;
}
// A counter declared before the loop and set in the loop's init.
float counter_set_in_init() {
    int i;
    float s = 0.0;
    for (i = 0; i < 4; ++i) s += float(i);
    return s + float(i);
}
// A do-while body runs before its condition.
float do_while_writes_first() {
    float z;
    do {
        z = uv.y * 2.0;
    } while (z > 10.0);
    return z;
}
// a = b = value writes both.
float chained_assignment() {
    float a, b;
    a = b = uv.x;
    return a + b;
}
// Constructors and copies initialise whole structs and matrices.
float struct_constructor() {
    Light key = Light(vec3(1.0), 2.0);
    Light fill;
    fill = key;
    return fill.power + key.color.r;
}
float matrix_by_columns() {
    mat3 m;
    m[0] = vec3(1.0, 0.0, 0.0);
    m[1] = vec3(0.0, 1.0, 0.0);
    m[2] = vec3(0.0, 0.0, 1.0);
    return (m * vec3(uv, 1.0)).z;
}
// Every component written before the vector is read.
vec3 all_components() {
    vec3 n;
    n.xy = uv;
    n.z = 1.0;
    return n;
}
// An out parameter written, then updated.
void out_written_then_updated(out float r) {
    r = uv.x;
    r *= 2.0;
}
// Either branch writes, or the function returns before the read.
float written_or_returned() {
    float x;
    if (useBase) {
        x = 1.0;
    } else {
        return 0.0;
    }
    return x;
}
// A const local and a loop variable are initialised where declared.
float const_and_loop_variable() {
    const float kScale = 0.5;
    float s = 0.0;
    for (int j = 0; j < 2; ++j) s += kScale * float(j);
    return s;
}

void main()
{
    float r;
    out_written_then_updated(r);
    FragColor = vec4(builtin_out_arguments() + two_out_parameters() + counter_set_in_init() + do_while_writes_first() +
                     chained_assignment() + struct_constructor() + matrix_by_columns() + all_components().z + r +
                     written_or_returned() + const_and_loop_variable());
}
