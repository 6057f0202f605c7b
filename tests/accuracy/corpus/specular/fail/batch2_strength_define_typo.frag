#version 330 core
// cause: specular
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

#define AMBIENT_STRENGTH 0.1
#define SPECULAR_STRENGTH 5.0

vec3 calcPhong(vec3 n, vec3 fragPos)
{
    vec3 L = normalize(lightPos - fragPos);
    vec3 V = normalize(viewPos - fragPos);
    vec3 R = reflect(-L, n);

    vec3 result = AMBIENT_STRENGTH * lightColor;
    result += max(dot(n, L), 0.0) * lightColor;
    result += lightColor * SPECULAR_STRENGTH
            * pow(max(dot(V, R), 0.0), 32.0);
    return result;
}

void main()
{
    vec3 n = normalize(Normal);
    FragColor = vec4(calcPhong(n, FragPos) * objectColor, 1.0);
}
