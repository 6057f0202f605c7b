#version 330 core
// cause: ambient
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;

#define AMBIENT_STRENGTH 0.01

vec3 calcPhong(vec3 n, vec3 fragPos)
{
    vec3 ambient = AMBIENT_STRENGTH * lightColor;

    vec3 l = normalize(lightPos - fragPos);
    float diff = max(dot(n, l), 0.0);
    vec3 diffuse = diff * lightColor;

    return ambient + diffuse;
}

void main()
{
    vec3 nrm = normalize(Normal);
    vec3 light = calcPhong(nrm, FragPos);
    FragColor = vec4(light * objectColor, 1.0);
}
