#version 330 core
// cause: light-colour
out vec4 FragColor;

in vec3 Normal;
in vec3 FragPos;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;

void main()
{
    // ambiente
    vec3 ambient = 0.1 * lightColor;

    // difusa
    vec3 N = normalize(Normal);
    vec3 L = normalize(lightPos - FragPos);
    float d = max(dot(N, L), 0.0);
    vec3 diffuse = d * objectColor;

    vec3 result = (ambient + diffuse) * objectColor;
    FragColor = vec4(result, 1.0);
}
