#version 330 core
// cause: shininess
out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;

const float SHININESS = 256.0;

vec3 phong(vec3 N, vec3 L, vec3 V)
{
    vec3 amb = 0.1 * lightColor;
    vec3 dif = max(dot(N, L), 0.0) * lightColor;
    vec3 R = reflect(-L, N);
    vec3 spc = 0.5 * pow(max(dot(V, R), 0.0), SHININESS) * lightColor;
    return amb + dif + spc;
}

void main()
{
    vec3 N = normalize(Normal);
    vec3 L = normalize(lightPos - FragPos);
    vec3 V = normalize(viewPos - FragPos);
    FragColor = vec4(phong(N, L, V) * objectColor, 1.0);
}
