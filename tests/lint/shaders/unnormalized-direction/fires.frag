#version 330 core
// Directions that are not unit length by construction, reaching dot() or reflect(): one function a case.
in vec3 Normal;
in vec3 FragPos;
in VS_OUT { vec3 tangentLightDir; } fs_in;
uniform vec3 lightPos;
uniform vec3 viewPos;
out vec4 FragColor;

float point_minus_point() {
    vec3 norm = normalize(Normal);
    vec3 lightDir = lightPos - FragPos;
    return max(dot(norm, lightDir), 0.0); // EXPECT: note@:26 unnormalized-direction "dot() of 'lightDir', which may not be unit length: it is a difference of two points, as long as their distance; the cosine dot() gives is scaled by its length. Normalize it: normalize(lightDir)"
}
float interpolated_normal() {
    vec3 lightDir = normalize(lightPos - FragPos);
    return dot(Normal, lightDir); // EXPECT: warning@:16 unnormalized-direction "dot() of 'Normal', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(Normal)"
}
float normal_through_local() {
    vec3 norm = Normal;
    vec3 lightDir = normalize(lightPos - FragPos);
    float d = dot(norm, lightDir); // EXPECT: warning@:19 unnormalized-direction "dot() of 'norm', which may not be unit length: it is an interpolated input"
    return d + dot(lightDir, norm); // reported once, where 'norm' is first used
}
float halfway_not_normalized() {
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 halfwayDir = lightDir + viewDir;
    return pow(max(dot(norm, halfwayDir), 0.0), 32.0); // EXPECT: note@:30 unnormalized-direction "it is a sum of two directions, up to 2 long"
}
float expression_argument() {
    vec3 norm = normalize(Normal);
    return dot(norm, viewPos - FragPos); // EXPECT: note@:22 unnormalized-direction "dot() of a vector, which may not be unit length: it is a difference of two points, as long as their distance; the cosine dot() gives is scaled by its length. Normalize it: normalize(...)"
}
float reflect_of_unnormalized() {
    vec3 norm = normalize(Normal);
    vec3 lightDir = lightPos - FragPos;
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    return dot(viewDir, reflectDir); // EXPECT: note@:25 unnormalized-direction "'reflectDir', which may not be unit length: it is the reflection of a difference of two points"
}
vec3 reflect_about_unnormalized_normal() {
    vec3 viewDir = normalize(viewPos - FragPos);
    return reflect(-viewDir, Normal); // EXPECT: warning@:30 unnormalized-direction "reflect() of 'Normal', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the direction reflect() gives is wrong. Normalize it: normalize(Normal)"
}
float one_branch_forgets(bool b) {
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    if (b) lightDir = lightPos - FragPos;
    return dot(norm, lightDir); // EXPECT: note@:22 unnormalized-direction "'lightDir', which may not be unit length: it is a difference of two points"
}
float compound_assignment() {
    vec3 norm = normalize(Normal);
    vec3 toLight = lightPos;
    toLight -= FragPos;
    return dot(norm, toLight); // EXPECT: note@:22 unnormalized-direction "'toLight', which may not be unit length: it is a difference of two points"
}
float block_member() {
    vec3 norm = normalize(Normal);
    return dot(norm, fs_in.tangentLightDir); // EXPECT: warning@:22 unnormalized-direction "dot() of 'fs_in.tangentLightDir', which may not be unit length: it is an interpolated input: interpolation between the vertices shortens it; the cosine dot() gives is scaled by its length. Normalize it: normalize(fs_in.tangentLightDir)"
}

void main()
{
    float s = point_minus_point() + interpolated_normal() + normal_through_local() + halfway_not_normalized() +
              expression_argument() + reflect_of_unnormalized() + reflect_about_unnormalized_normal().x +
              one_branch_forgets(FragPos.x > 0.0) + compound_assignment() + block_member();
    FragColor = vec4(vec3(s), 1.0);
}
