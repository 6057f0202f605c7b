#version 330 core
// cause: object-colour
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

vec3 phong(vec3 n, vec3 l, vec3 v)
{
    vec3 r = reflect(-l, n);
    vec3 a = light.ambient * material.ambient;
    vec3 d = light.diffuse * (max(dot(n, l), 0.0) * material.diffuse);
    vec3 s = light.specular * (pow(max(dot(v, r), 0.0), material.shininess) * material.specular);
    return a + d + s;
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 v = normalize(viewPos - FragPos);
    // times the object colour, like in example 22
    vec3 result = phong(n, l, v) * material.diffuse;
    FragColor = vec4(result, 1.0);
}
