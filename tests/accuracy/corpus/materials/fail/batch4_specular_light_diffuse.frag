#version 330 core
// cause: specular
struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

struct Light {
    vec3 position;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

uniform Material material;
uniform Light light;
uniform vec3 lightPos;
uniform vec3 viewPos;

in vec3 Normal;
in vec3 FragPos;
out vec4 FragColor;

vec3 ambientTerm()
{
    return light.ambient * material.ambient;
}

vec3 diffuseTerm(vec3 N, vec3 L)
{
    float diff = max(dot(N, L), 0.0);
    return light.diffuse * (diff * material.diffuse);
}

vec3 specularTerm(vec3 N, vec3 L, vec3 V)
{
    vec3 R = reflect(-L, N);
    float spec = pow(max(dot(V, R), 0.0), material.shininess);
    return light.diffuse * (spec * material.specular);
}

void main()
{
    vec3 N = normalize(Normal);
    vec3 L = normalize(lightPos - FragPos);
    vec3 V = normalize(viewPos - FragPos);

    vec3 result = ambientTerm() + diffuseTerm(N, L) + specularTerm(N, L, V);
    FragColor = vec4(result, 1.0);
}
