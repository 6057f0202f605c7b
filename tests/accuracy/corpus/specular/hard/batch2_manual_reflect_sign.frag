#version 330 core
// cause: reflection
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

// reflect l about n (l points towards the light)
vec3 myReflect(vec3 l, vec3 n)
{
    return 2.0 * dot(n, l) * n + l;
}

float phongSpec(vec3 n, vec3 l, vec3 v)
{
    vec3 r = myReflect(l, n);
    return pow(max(dot(v, r), 0.0), 32.0);
}

void main()
{
    vec3 nrm = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 v = normalize(viewPos - FragPos);

    vec3 ambient  = 0.1 * lightColor;
    vec3 diffuse  = max(dot(nrm, l), 0.0) * lightColor;
    vec3 specular = 0.5 * phongSpec(nrm, l, v) * lightColor;

    FragColor = vec4((ambient + diffuse + specular) * objectColor, 1.0);
}
