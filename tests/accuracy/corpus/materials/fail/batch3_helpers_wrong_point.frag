#version 330 core
// cause: light-direction specular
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

// light vector from a point on the surface
vec3 toLight(Light L, vec3 p)
{
    return normalize(L.position - p);
}

vec3 ambientTerm(Light L, Material M)
{
    return L.ambient * M.ambient;
}

vec3 diffuseTerm(Light L, Material M, vec3 n, vec3 l)
{
    return L.diffuse * (max(dot(n, l), 0.0) * M.diffuse);
}

vec3 specularTerm(Light L, Material M, vec3 n, vec3 l, vec3 v)
{
    float specularStrength = 0.5;   // from example 22
    vec3 r = reflect(-l, n);
    float s = pow(max(dot(v, r), 0.0), M.shininess);
    return specularStrength * L.specular * (s * M.specular);
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = toLight(light, n);
    vec3 v = normalize(viewPos - FragPos);

    vec3 colour = ambientTerm(light, material);
    colour += diffuseTerm(light, material, n, l);
    colour += specularTerm(light, material, n, l, v);
    FragColor = vec4(colour, 1.0);
}
