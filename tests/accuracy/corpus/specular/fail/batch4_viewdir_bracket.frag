#version 330 core
// cause: view-direction
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

vec3 phong(vec3 n, vec3 l, vec3 v)
{
    float ambientStrength = 0.1;
    float specularStrength = 0.5;

    vec3 ambient = ambientStrength * lightColor;
    vec3 diffuse = max(dot(n, l), 0.0) * lightColor;
    vec3 r = reflect(-l, n);
    vec3 specular = specularStrength * pow(max(dot(v, r), 0.0), 32) * lightColor;
    return ambient + diffuse + specular;
}

void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos) - FragPos;

    FragColor = vec4(phong(norm, lightDir, viewDir) * objectColor, 1.0);
}
