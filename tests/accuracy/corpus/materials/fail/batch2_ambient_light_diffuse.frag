#version 330 core
// cause: ambient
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
    vec3 nrm = normalize(Normal);
    vec3 luz = normalize(lightPos - FragPos);
    vec3 ojo = normalize(viewPos - FragPos);

    float d = max(dot(nrm, luz), 0.0);
    float s = pow(max(dot(ojo, reflect(-luz, nrm)), 0.0), material.shininess);

    vec3 amb  = light.diffuse  * material.ambient;
    vec3 diff = light.diffuse  * (d * material.diffuse);
    vec3 spec = light.specular * (s * material.specular);

    FragColor = vec4(amb + diff + spec, 1.0);
}
