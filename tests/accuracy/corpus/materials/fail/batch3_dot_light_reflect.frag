#version 330 core
// cause: view-direction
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
    Material m = material;
    Light    l = light;

    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);

    float diff = max(dot(norm, lightDir), 0.0);
    float spec = pow(max(dot(lightDir, reflectDir), 0.0), m.shininess);

    vec3 ambient  = l.ambient  * m.ambient;
    vec3 diffuse  = l.diffuse  * (diff * m.diffuse);
    vec3 specular = l.specular * (spec * m.specular);

    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
