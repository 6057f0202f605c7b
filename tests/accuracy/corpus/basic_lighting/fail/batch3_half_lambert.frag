#version 330 core
// cause: diffuse
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;

float lambert(vec3 n, vec3 l)
{
    // remap [-1,1] -> [0,1], softer than max()
    return dot(n, l) * 0.5 + 0.5;
}

void main()
{
    vec3 ambient = 0.1 * lightColor;
    vec3 N = normalize(Normal);
    vec3 L = normalize(lightPos - FragPos);
    vec3 diffuse = lambert(N, L) * lightColor;
    vec3 result = (ambient + diffuse) * objectColor;
    FragColor = vec4(result, 1.0);
}
