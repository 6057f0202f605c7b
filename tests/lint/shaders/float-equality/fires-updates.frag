#version 330 core
// Locals made arithmetic after their declaration: by a compound assignment or an increment,
// or by a write to the component that is compared, and an update later in a loop body.
in vec3 Normal;
in vec2 uv;
out vec4 FragColor;

void main()
{
    vec3 c = vec3(0.0);
    float t = uv.x;
    t *= 3.0;
    if (t == 1.0) c.r = 1.0; // EXPECT: note@:11 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    float u = uv.y;
    u += 0.25;
    if (u != 0.5) c.g = 1.0; // EXPECT: note@:11 float-equality "floating-point comparison with '!=' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    float w = uv.x;
    w++;
    if (w == 2.0) c.b = 1.0; // EXPECT: note@:11 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    vec3 h = Normal;
    h.x = uv.x * 3.0;
    if (h.x == 1.0) c.r += 0.5; // EXPECT: note@:13 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (h.xy == vec2(1.0)) c.g += 0.5; // EXPECT: note@:14 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (h == vec3(1.0)) c.b += 0.5; // EXPECT: note@:11 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    vec3 g = Normal;
    g.y /= 2.0;
    if (g.y == 0.5) c.r += 0.25; // EXPECT: note@:13 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    // An update later in a loop body reaches the test on the next iteration.
    float k = uv.y;
    for (int i = 0; i < 4; ++i) {
        if (k == 0.5) c.g += 0.25; // EXPECT: note@:15 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
        k *= 0.5;
    }
    FragColor = vec4(c, 1.0);
}
