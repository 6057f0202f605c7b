#version 330 core
// cause: shininess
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

// the devernay table gives shininess as a fraction of 128
#define SHININESS_SCALE 128.0

void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);

    float diff = max(dot(norm, lightDir), 0.0);
    float exponent = material.shininess * SHININESS_SCALE;
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), exponent);

    vec3 colour = light.ambient * material.ambient;
    colour += light.diffuse * (diff * material.diffuse);
    colour += light.specular * (spec * material.specular);
    FragColor = vec4(colour, 1.0);
}
