#version 330 core
in vec3 Normal;
in vec3 FragPos;
out vec4 FragColor;
struct Light { vec3 position; vec3 direction; vec3 specular; };
uniform Light light;
uniform vec3 viewPos;
void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(light.position - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    vec3 incident = normalize(FragPos - light.position);
    vec3 mirrored = reflect(incident, norm) + reflect(normalize(light.direction), norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), 32.0) + max(mirrored.x, 0.0);
    FragColor = vec4(light.specular * spec, 1.0);
}
