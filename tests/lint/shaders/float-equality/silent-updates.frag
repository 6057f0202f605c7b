#version 330 core
// Writes that leave the compared value exact: another component computed, a copied input
// updated by a non-arithmetic operation, a write after the test, an update an exact value
// replaces (clamp), a value compared with itself. No finding.
in vec3 Normal;
in vec2 uv;
flat in int id;
uniform sampler2D tex;
out vec4 FragColor;

void main()
{
    vec3 c = vec3(0.0);
    // Only h.x is computed: h.y and h.z still hold the input's flags.
    vec3 h = Normal;
    h.x = uv.x * 3.0;
    if (h.y == 1.0) c.r = 1.0;
    if (h.z != 0.0) c.g = 1.0;
    // A component overwritten with a constant it is compared with (a "was it set" test).
    vec3 m = vec3(-1.0);
    if (uv.x > 0.5) m.x = uv.x * 2.0;
    if (m.x == -1.0) c.b = 1.0;
    // An integer counter updated and compared: not floating point.
    int n = id;
    n += 2;
    if (n == 3) c.r += 0.5;
    // Two texels compared before one of them is moved on: the update comes after the test.
    vec3 start = texture(tex, uv).xyz;
    vec3 stop = texture(tex, uv + 0.5).xyz;
    if (start == stop) discard;
    start += (stop - start) * 0.5;
    // An accumulated alpha clamped after each step: clamp() gives exactly 1.0 when saturated.
    vec4 acc = vec4(0.0);
    for (int i = 0; i < 8; ++i) {
        if (acc.a == 1.0) break;
        acc.a += uv.x * 0.25;
        acc.a = clamp(acc.a, 0.0, 1.0);
        acc.rgb += vec3(uv, 1.0) * 0.1;
    }
    // A value compared with itself: the NaN test of shaders older than isnan().
    float q = uv.x / uv.y;
    if (q != q) q = 0.0;
    FragColor = vec4(c + start + acc.rgb + q, 1.0);
}
