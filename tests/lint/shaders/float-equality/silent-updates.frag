#version 330 core
// Writes that leave the compared value exact: another component computed, a copied input
// updated by a non-arithmetic operation. No finding.
in vec3 Normal;
in vec2 uv;
flat in int id;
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
    FragColor = vec4(c, 1.0);
}
