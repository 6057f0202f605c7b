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

vec3 calcPhong(vec3 n, vec3 fragPos)
{
    vec3 L = normalize(lightPos - fragPos);
    vec3 V = normalize(viewPos - fragPos);
    vec3 R = reflect(-L, n);

    float diff = max(dot(n, L), 0.0);
    float spec = pow(max(dot(V, R), 0.0), material.shininess);

    vec3 result = light.ambient * material.ambient;
    result += light.diffuse * (diff * material.diffuse);
    result += light.ambient * (spec * material.specular);
    return result;
}

void main()
{
    vec3 nrm = normalize(Normal);
    FragColor = vec4(calcPhong(nrm, FragPos), 1.0);
}
