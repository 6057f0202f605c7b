#version 330 core
// The chapters' code and the vectors the rule does not judge: nothing to report.
in vec3 Normal;
in vec3 FragPos;
in vec3 ourColor;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightDirection;  // the application's: it may normalize it
uniform samplerCube skybox;
out vec4 FragColor;

float phong() {
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    return max(dot(norm, lightDir), 0.0) + pow(max(dot(viewDir, reflectDir), 0.0), 32.0) +
           pow(max(dot(norm, halfwayDir), 0.0), 16.0);
}
float renormalized_later() {
    vec3 lightDir = lightPos - FragPos;
    float distance = length(lightDir);
    lightDir = normalize(lightDir);
    return dot(normalize(Normal), lightDir) / (distance * distance);
}
float squared_length() {
    vec3 d = lightPos - FragPos;
    return dot(d, d) + dot(lightPos - FragPos, lightPos - FragPos);
}
float luminance() {
    return dot(ourColor, vec3(0.2126, 0.7152, 0.0722));
}
float uniform_direction() {
    return max(dot(normalize(Normal), -lightDirection), 0.0);
}
vec3 cube_map_lookup() {
    vec3 I = FragPos - viewPos;  // a lookup needs a direction, not a unit vector
    return texture(skybox, reflect(I, normalize(Normal))).rgb;
}
float faceforward_normal() {
    vec3 n = faceforward(normalize(Normal), FragPos - viewPos, normalize(Normal));
    return dot(n, normalize(lightPos - FragPos));
}
vec3 into_tangent_space(vec3 t, vec3 b) {
    vec3 toLight = lightPos - FragPos;  // the length is kept: the caller's falloff uses it
    vec3 n = normalize(Normal);
    vec3 v;
    v.x = dot(toLight, n);
    return vec3(v.x, dot(toLight, b), dot(toLight, n));
}

void main()
{
    FragColor = vec4(vec3(phong() + renormalized_later() + squared_length() + luminance() + uniform_direction() +
                          faceforward_normal()) + cube_map_lookup() +
                     into_tangent_space(normalize(FragPos), normalize(viewPos)), 1.0);
}
