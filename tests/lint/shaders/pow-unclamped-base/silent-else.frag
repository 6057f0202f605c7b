#version 330 core
// The else side of a guard: a base that the condition bounds from below when it is false
// (s <= 0.0 ? 0.0 : pow(s, e); if (s <= 0.0) ... else pow(s, e)): no finding.
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform float shininess;
out vec4 FragColor;

float ternary_else(vec3 n, vec3 l) {
    float s = dot(n, l);
    return s <= 0.0 ? 0.0 : pow(s, shininess);
}
float if_else(vec3 n, vec3 l) {
    float s = dot(n, l);
    float b;
    if (s <= 0.0) b = 0.0;
    else b = pow(s, shininess);
    return b;
}
float braced_else(vec3 n, vec3 l) {
    float s = dot(n, l);
    float b = 0.0;
    if (s < 0.0) {
        b = 0.0;
    } else {
        b = pow(s, shininess);
    }
    return b;
}
// The guard written the other way round: 0.0 >= s.
float reversed_else(vec3 n, vec3 l) {
    float s = dot(n, l);
    return 0.0 >= s ? 0.0 : pow(s, shininess);
}
// Either part of an || is false in the else branch.
float or_else(vec3 n, vec3 l, float cutoff) {
    float s = dot(n, l);
    if (cutoff > 1.0 || s <= cutoff) return 0.0;
    else return pow(s, shininess);
}
// A negated test whose else branch bounds the base: else-if chains.
float else_if(vec3 n, vec3 l) {
    float s = dot(n, l);
    if (s <= 0.0) return 0.0;
    else if (s > 0.99) return 1.0;
    else return pow(s, shininess);
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    float total = ternary_else(n, l) + if_else(n, l) + braced_else(n, l) + reversed_else(n, l) + or_else(n, l, 0.5) +
                  else_if(n, l);
    FragColor = vec4(vec3(total), 1.0);
}
