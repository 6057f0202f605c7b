#version 330 core
// cause: view-direction
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;

void main()
{
    vec3 ambient = 0.1 * lightColor;

    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    float diff = max(dot(n, l), 0.0);
    vec3 diffuse = diff * lightColor;

    // vector from the eye to the fragment
    vec3 v = normalize(FragPos - viewPos);
    vec3 r = reflect(-l, n);
    float spec = pow(max(dot(v, r), 0.0), 32);
    vec3 specular = 0.5 * spec * lightColor;

    vec3 result = (ambient + diffuse + specular) * objectColor;
    FragColor = vec4(result, 1.0);
}
