#version 330 core
// == and != on the results of floating-point arithmetic: one case a line.
in vec3 Normal;
in vec3 FragPos;
in vec2 TexCoords;
uniform vec3 lightPos;
uniform float threshold;
out vec4 FragColor;

float helper(float x) { return x * 0.5; }

void main()
{
    vec3 c = vec3(0.0);
    vec3 l = lightPos - FragPos;
    vec3 n = normalize(Normal), ln = normalize(l);
    float d = dot(n, ln);
    float len = length(l);
    float ratio = TexCoords.x / TexCoords.y;
    if (dot(n, ln) == 0.0) c.r = 1.0; // EXPECT: note@:20 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (d == 0.0) c.r = 0.5; // EXPECT: note@:11 float-equality "floating-point comparison with '==' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (len != 1.0) c.g = 1.0; // EXPECT: note@:13 float-equality "floating-point comparison with '!=' of a computed value: exact equality is unreliable; compare with a tolerance, e.g. abs(a - b) < 1e-5"
    if (ratio == 1.0) c.b = 1.0; // EXPECT: note@:15 float-equality "comparison with '==' of a computed value"
    if (TexCoords.x + TexCoords.y == 1.0) c.b = 0.5; // EXPECT: note@:35 float-equality "comparison with '==' of a computed value"
    if (TexCoords.x * 2.0 != threshold) c.r = 0.2; // EXPECT: note@:27 float-equality "comparison with '!=' of a computed value"
    if (threshold == TexCoords.y - 0.5) c.g = 0.2; // EXPECT: note@:19 float-equality "comparison with '==' of a computed value"
    if (length(Normal) == 1.0) c.b = 0.2; // EXPECT: note@:24 float-equality "comparison with '==' of a computed value"
    if (sqrt(threshold) == 2.0) c.r = 0.3; // EXPECT: note@:25 float-equality "comparison with '==' of a computed value"
    if (normalize(l) == Normal) c.g = 0.3; // EXPECT: note@:22 float-equality "comparison with '==' of a computed value"
    if (-d == 0.5) c.b = 0.3; // EXPECT: note@:12 float-equality "comparison with '==' of a computed value"
    if (l.x == l.y) c.r = 0.4; // EXPECT: note@:13 float-equality "comparison with '==' of a computed value"
    if (vec2(d, len) == vec2(0.0)) c.g = 0.4; // EXPECT: note@:22 float-equality "comparison with '==' of a computed value"
    if ((d > 0.0 ? d : len) == 1.0) c.b = 0.4; // EXPECT: note@:29 float-equality "comparison with '==' of a computed value"
    if (fract(TexCoords.x * 10.0) == 0.5) c.r = 0.6; // EXPECT: note@:35 float-equality "comparison with '==' of a computed value"
    bool same = mix(d, len, 0.5) == threshold; // EXPECT: note@:34 float-equality "comparison with '==' of a computed value"
    if (same) c.g = 0.6;
    float accum = 0.0;
    accum = accum + d;
    if (accum == 3.0) c.b = 0.6; // EXPECT: note@:15 float-equality "comparison with '==' of a computed value"
    if (pow(d, 2.0) != 0.0) c.r = 0.7; // EXPECT: note@:21 float-equality "comparison with '!=' of a computed value", warning@:9 pow-unclamped-base
    FragColor = vec4(c, 1.0);
}
