#version 330 core
// cause: light-direction
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;

void main()
{
    // ambient
    float ambientStrength = 0.1;
    vec3 ambient = ambientStrength * lightColor;

    // diffuse
    vec3 nrm = normalize(Normal);
    vec3 toLight = lightPos - FragPos;
    vec3 lightDir = normalize(toLight);
    float diff = max(dot(nrm, toLight),
                     0.0);
    vec3 diffuse = diff * lightColor;

    vec3 result = (ambient + diffuse) * objectColor;
    FragColor = vec4(result, 1.0);
}
