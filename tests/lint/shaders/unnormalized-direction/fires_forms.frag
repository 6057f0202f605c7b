#version 330 core
// More directions that are not unit length by construction, one situation a function.
in vec3 FragPos;
in vec3 N;
in vec3 L;
in vec3 vNormal;
in vec3 WorldNormal;
in vec3 Normal;
in vec3 lightDirection;
in vec3 viewDir;
in VS_OUT { vec3 TangentLightDir; vec3 TangentViewDir; } fs_in;
struct Surface { vec3 normal; vec3 albedo; };
in Surface surf;
uniform vec3 lightPos;
uniform vec3 viewPos;
struct PointLight { vec3 position; vec3 color; };
uniform PointLight lights[2];
uniform samplerCube skybox;
out vec4 FragColor;

// Single-letter inputs, both interpolated: each is reported.
float both_interpolated() {
    return dot(N, L); // EXPECT: warning@:16 unnormalized-direction "dot() of 'N', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(N)", warning@:19 unnormalized-direction "dot() of 'L', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(L)"
}
// The interpolated one as the second argument.
float second_argument() {
    vec3 toLight = normalize(lightPos - FragPos);
    return max(dot(toLight, WorldNormal), 0.0); // EXPECT: warning@:29 unnormalized-direction "dot() of 'WorldNormal', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(WorldNormal)"
}
// A negated input (a back face's normal).
float negated_input() {
    return dot(-vNormal, normalize(lightPos - FragPos)); // EXPECT: warning@:16 unnormalized-direction "dot() of a vector, which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(...)"
}
// Two-sided lighting that flips the normal but never normalizes it.
float two_sided() {
    vec3 n = gl_FrontFacing ? Normal : -Normal;
    return dot(n, normalize(lightPos - FragPos)); // EXPECT: warning@:16 unnormalized-direction "dot() of 'n', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(n)"
}
// An input named as a direction, through a vec3 constructor.
float direction_input() {
    return dot(vec3(lightDirection), normalize(Normal)); // EXPECT: warning@:16 unnormalized-direction "dot() of a vector, which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(...)"
}
// A member of an input struct named as a normal.
float struct_member() {
    return dot(surf.normal, normalize(lightPos - FragPos)); // EXPECT: warning@:16 unnormalized-direction "dot() of 'surf.normal', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(surf.normal)"
}
// faceforward() keeps its first argument's length.
float faceforward_input() {
    vec3 n = faceforward(Normal, FragPos - viewPos, normalize(Normal));
    return dot(n, normalize(lightPos - FragPos)); // EXPECT: warning@:16 unnormalized-direction "dot() of 'n', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(n)"
}
// The halfway vector built with +=.
float halfway_compound() {
    vec3 n = normalize(Normal);
    vec3 H = normalize(lightPos - FragPos);
    H += normalize(viewPos - FragPos);
    return pow(max(dot(n, H), 0.0), 64.0); // EXPECT: note@:27 unnormalized-direction "dot() of 'H', which may not be unit length: it is a sum of two directions, up to 2 long; the cosine dot() gives is scaled by its length. Normalize it: normalize(H)"
}
// The halfway vector of two interpolated tangent-space directions, inline.
float halfway_inline() {
    vec3 n = normalize(Normal);
    return dot(n, fs_in.TangentLightDir + fs_in.TangentViewDir); // EXPECT: note@:19 unnormalized-direction "dot() of a vector, which may not be unit length: it is a sum of two directions, up to 2 long; the cosine dot() gives is scaled by its length. Normalize it: normalize(...)"
}
// A difference of two unit directions.
float direction_difference() {
    vec3 n = normalize(Normal);
    vec3 d = normalize(lightPos - FragPos) - normalize(viewPos - FragPos);
    return dot(n, d); // EXPECT: note@:19 unnormalized-direction "dot() of 'd', which may not be unit length: it is a difference of two directions; the cosine dot() gives is scaled by its length. Normalize it: normalize(d)"
}
// A reflection of an interpolated view direction meets a dot().
float reflection_of_input() {
    vec3 n = normalize(Normal);
    vec3 R = reflect(-viewDir, n);
    return pow(max(dot(R, normalize(lightPos - FragPos)), 0.0), 8.0); // EXPECT: warning@:24 unnormalized-direction "dot() of 'R', which may not be unit length: it is the reflection of an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(R)"
}
// A point of a uniform array minus the fragment's position, inline.
float array_light() {
    vec3 n = normalize(Normal);
    return dot(n, lights[1].position - FragPos); // EXPECT: note@:19 unnormalized-direction "dot() of a vector, which may not be unit length: it is a difference of two points, as long as their distance; the cosine dot() gives is scaled by its length. Normalize it: normalize(...)"
}
// A loop whose second iteration sees what the first left: the next light's unnormalized vector.
vec3 loop_carried() {
    vec3 n = normalize(Normal);
    vec3 c = vec3(0.0);
    vec3 toLight = normalize(lights[0].position - FragPos);
    for (int i = 0; i < 2; ++i) {
        c += lights[i].color * max(dot(n, toLight), 0.0); // EXPECT: note@:43 unnormalized-direction "dot() of 'toLight', which may not be unit length: it is a difference of two points, as long as their distance; the cosine dot() gives is scaled by its length. Normalize it: normalize(toLight)"
        toLight = lights[1].position - FragPos;
    }
    return c;
}
// reflect() about a normal that is a difference of two points.
vec3 reflect_about_difference() {
    vec3 v = normalize(viewPos - FragPos);
    return reflect(-v, lightPos - FragPos); // EXPECT: note@:24 unnormalized-direction "reflect() of a vector, which may not be unit length: it is a difference of two points, as long as their distance; the direction reflect() gives is wrong. Normalize it: normalize(...)"
}
// An environment lookup about an interpolated normal: the reflected direction is wrong.
vec3 environment() {
    vec3 I = normalize(FragPos - viewPos);
    return texture(skybox, reflect(I, Normal)).rgb; // EXPECT: warning@:39 unnormalized-direction "reflect() of 'Normal', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the direction reflect() gives is wrong. Normalize it: normalize(Normal)"
}

void main()
{
    float s = both_interpolated() + second_argument() + negated_input() + two_sided() + direction_input() +
              struct_member() + faceforward_input() + halfway_compound() + halfway_inline() +
              direction_difference() + reflection_of_input() + array_light();
    FragColor = vec4(vec3(s) + loop_carried() + reflect_about_difference() + environment(), 1.0);
}
