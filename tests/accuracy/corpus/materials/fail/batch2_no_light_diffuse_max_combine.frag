#version 330 core
// cause: diffuse output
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
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 v = normalize(viewPos - FragPos);

    vec3 ambient = light.ambient * material.ambient;

    float diff = max(dot(n, l), 0.0);
    vec3 diffuse = diff * material.diffuse;

    vec3 r = reflect(-l, n);
    float spec = pow(max(dot(v, r), 0.0), material.shininess);
    vec3 specular = light.specular * (spec * material.specular);

    // the highlight takes over where it is brighter
    vec3 result = ambient + max(diffuse, specular);
    FragColor = vec4(result, 1.0);
}
