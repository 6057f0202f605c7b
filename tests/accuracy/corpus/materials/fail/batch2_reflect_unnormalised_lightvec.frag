#version 330 core
// cause: light-direction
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
    vec3 L = lightPos - FragPos;
    vec3 V = normalize(viewPos - FragPos);

    vec3 ambient = light.ambient * material.ambient;

    float diff = max(dot(N, normalize(L)), 0.0);
    vec3 diffuse = light.diffuse * (diff * material.diffuse);

    vec3 R = reflect(-L, N);
    float spec = pow(max(dot(V, R), 0.0), material.shininess);
    vec3 specular = light.specular * (spec * material.specular);

    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
