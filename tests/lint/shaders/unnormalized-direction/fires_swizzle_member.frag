#version 330 core
// An interpolated normal behind a swizzle that changes nothing (Normal.xyz, n.rgb), and a
// member of a local struct set to a point minus a point.
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
out vec4 FragColor;

struct Surface { vec3 toLight; vec3 toEye; };

void main()
{
    float d = dot(Normal.xyz, normalize(lightPos - FragPos)); // EXPECT: warning@:19 unnormalized-direction "dot() of 'Normal.xyz', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(Normal.xyz)"
    vec3 n = Normal.rgb;
    d += dot(n, normalize(viewPos - FragPos)); // EXPECT: warning@:14 unnormalized-direction "dot() of 'n', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(n)"
    Surface s;
    s.toLight = lightPos - FragPos;
    s.toEye = normalize(viewPos - FragPos);
    vec3 u = normalize(n);
    d += dot(u, s.toLight); // EXPECT: note@:17 unnormalized-direction "dot() of 's.toLight', which may not be unit length: it is a difference of two points, as long as their distance; the cosine dot() gives is scaled by its length. Normalize it: normalize(s.toLight)"
    d += dot(u, s.toEye);
    FragColor = vec4(vec3(d), 1.0);
}
