#version 330 core
// cause: view-direction output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);

    float diff = max(dot(norm, lightDir), 0.0);
    float spec = pow(max(dot(norm, reflectDir), 0.0), 32);

    vec3 base = (0.1 * lightColor + diff * lightColor) * objectColor;
    // 高光: blend towards the light colour
    vec3 result = mix(base, lightColor, 0.5 * spec);
    FragColor = vec4(result, 1.0);
}
