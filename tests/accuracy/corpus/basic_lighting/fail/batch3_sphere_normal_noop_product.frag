#version 330 core
// cause: normal object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;

void main()
{
    vec3 ambient = 0.1 * lightColor;

    // the cube is centred, so the normal points away from the centre
    vec3 norm = normalize(FragPos);
    vec3 lightDir = normalize(lightPos - FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = diff * lightColor;

    vec3 result = ambient + diffuse;
    result * objectColor;
    FragColor = vec4(result, 1.0);
}
