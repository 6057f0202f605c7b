#version 330 core
// cause: light-direction
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;

in vec3 Normal;
in vec3 FragPos;

vec3 lambert(vec3 n, vec3 l, vec3 col)
{
    return max(dot(n, l), 0.0) * col;
}

void main()
{
    vec3 ambient = 0.1 * lightColor;
    vec3 lightDir = normalize(lightPos);
    vec3 diffuse = lambert(normalize(Normal), lightDir, lightColor);
    FragColor = vec4((ambient + diffuse) * objectColor, 1.0);
}
