#version 330 core
// cause: specular view-direction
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
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);

    vec3 result = light.ambient * material.ambient;

    float diff = max(dot(norm, lightDir), 0.0);
    result += light.diffuse * (diff * material.diffuse);

    vec3 viewDir = FragPos;
    viewDir -= viewPos;
    viewDir = normalize(viewDir);
    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    result += light.specular * spec;

    FragColor = vec4(result, 1.0);
}
