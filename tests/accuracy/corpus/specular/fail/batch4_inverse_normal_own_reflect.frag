#version 330 core
// cause: normal reflection
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

// R = (N.L) N - L
vec3 myReflect(vec3 L, vec3 N)
{
    return dot(N, L) * N - L;
}

void main()
{
    vec3 N = normalize(Normal);
    vec3 L = normalize(lightPos - FragPos);
    vec3 V = normalize(viewPos - FragPos);

    vec3 ambient = 0.1 * lightColor;
    vec3 diffuse = max(dot(N, L), 0.0) * lightColor;

    vec3 R = myReflect(L, N);
    float spec = pow(max(dot(V, R), 0.0), 32.0);
    vec3 specular = 0.5 * spec * lightColor;

    vec3 result = (ambient + diffuse + specular) * objectColor;
    FragColor = vec4(result, 1.0);
}
