#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;

const float ambientStrength = 0.1;

void main()
{
    vec3 result = ambientStrength * lightColor;
    result = result * objectColor;

    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    float diff = max(dot(lightDir, norm), 0.0);
    vec3 diffuse = diff * lightColor;
    result += diffuse;

    FragColor = vec4(result, 1.0);
}
