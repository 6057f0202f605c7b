#version 330 core
// cause: light-colour shininess
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;
uniform vec3 viewPos;
in vec3 FragPos;
in vec3 Normal;

void main()
{
    vec3 N = normalize(Normal);
    vec3 lightDir2 = normalize(lightPos - FragPos);
    vec3 V = normalize(viewPos - FragPos);

    vec3 ambient = 0.1 * lightColor;
    vec3 diffuse = max(dot(N, lightDir2), 0.0) * lightColor;

    vec3 R = reflect(-lightDir2, N);
    float spec = pow(max(dot(V, R), 0.0), 16.0);
    vec3 specular = vec3(0.5 * spec);

    FragColor = vec4((ambient + diffuse + specular) * objectColor, 1.0);
}
