#version 330 core
// cause: reflection
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

// R = 2 (N.L) N - L, written out by hand (slides, lecture 5)
vec3 reflectOwn(vec3 L, vec3 N)
{
    float nl = dot(N, L);
    return 2.0 * nl - L;
}

void main()
{
    vec3 N = normalize(Normal);
    vec3 L = normalize(lightPos - FragPos);
    vec3 V = normalize(viewPos - FragPos);

    vec3 amb  = 0.1 * lightColor;
    vec3 diff = max(dot(N, L), 0.0) * lightColor;

    vec3 R = reflectOwn(L, N);
    float s = pow(max(dot(V, R), 0.0), 32.0);
    vec3 spec = 0.5 * s * lightColor;

    FragColor = vec4((amb + diff + spec) * objectColor, 1.0);
}
