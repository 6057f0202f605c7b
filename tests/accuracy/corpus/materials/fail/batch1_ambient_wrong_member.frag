#version 330 core
// cause: ambient
struct Light {
    vec3 position;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};
struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

uniform Light light;
uniform Material material;
uniform vec3 lightPos;
uniform vec3 viewPos;

in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;

void main()
{
    vec3 N = normalize(Normal);
    vec3 L = normalize(lightPos - FragPos);
    vec3 V = normalize(viewPos - FragPos);
    vec3 R = reflect(-L, N);

    vec3 ambient  = light.ambient * material.diffuse;   // ambient colour = surface colour
    vec3 diffuse  = light.diffuse * (max(dot(N, L), 0.0) * material.diffuse);
    vec3 specular = light.specular * (pow(max(dot(V, R), 0.0), material.shininess) * material.specular);

    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
