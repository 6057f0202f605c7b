#version 330 core
// cause: reflection
out vec4 FragColor;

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

in vec3 FragPos;
in vec3 Normal;
uniform vec3 viewPos;

void main()
{
    vec3 N = normalize(Normal);
    vec3 L = normalize(light.position - FragPos);
    vec3 V = normalize(viewPos - FragPos);
    // halfway vector between light and viewer, cheaper than reflect()
    vec3 H = normalize(L + V);

    vec3 ambient  = light.ambient * material.ambient;
    vec3 diffuse  = light.diffuse * (max(dot(N, L), 0.0) * material.diffuse);
    vec3 specular = light.specular * (pow(max(dot(N, H), 0.0), material.shininess) * material.specular);

    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
