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
    vec3 reflectDir = reflect(lightDir, norm); // EXPECT: note@:23 reflect-light-direction "reflect() expects the light-to-fragment direction,"
    vec3 sunDir = normalize(-light.direction);
    vec3 sunReflect = reflect(sunDir, norm); // EXPECT: note@:23 reflect-light-direction "reflect() expects the light-to-fragment direction,"
    float spec = pow(max(dot(viewDir, reflectDir + sunReflect), 0.0), 32.0);
    FragColor = vec4(light.specular * spec, 1.0);
}
