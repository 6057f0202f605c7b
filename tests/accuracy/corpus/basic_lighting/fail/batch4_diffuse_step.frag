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
    // ambient
    float ambientStrength = 0.1;
    vec3 ambient = ambientStrength * lightColor;

    // diffuse: the face is lit if it looks towards the light
    vec3 n = normalize(Normal);
    vec3 toLight = normalize(lightPos - FragPos);
    float diff = dot(n, toLight) > 0.0 ? 1.0 : 0.0;
    vec3 diffuse = diff * lightColor;

    vec3 result = (ambient + diffuse) * objectColor;
    FragColor = vec4(result, 1.0);
}
