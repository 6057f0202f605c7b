#version 330 core
// cause: specular
struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};
uniform Material material;

struct Light {
    vec3 position;

    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

uniform Light light;

out vec4 FragColor;
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;

void main()
{
    vec3 N = normalize(Normal);
    vec3 L = normalize(lightPos - FragPos);
    vec3 V = normalize(viewPos - FragPos);
    vec3 R = reflect(-L, N);

    vec3 ambient  = light.ambient * material.ambient;
    vec3 diffuse  = light.diffuse * (max(dot(N, L), 0.0) * material.diffuse);
    // specular light is always full white (slides)
    vec3 specular = vec3(1.0) * (pow(max(dot(V, R), 0.0), material.shininess) * material.specular);

    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
