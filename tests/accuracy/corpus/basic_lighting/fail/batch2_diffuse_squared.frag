#version 330 core
// cause: diffuse
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;

void main()
{
    float ambientStrength = 0.1;
    vec3 result = ambientStrength * lightColor;

    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    float diff = clamp(dot(norm, lightDir), 0.0, 1.0);
    diff *= diff;                       // softer falloff
    result += lightColor * diff;

    result *= objectColor;
    FragColor = vec4(result, 1.0);
}
