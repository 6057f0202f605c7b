#version 330 core
// cause: object-colour output
out vec4 FragColor;

in vec3 Normal;
in vec3 FragPos;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;

const float ambientStrength = 0.1f;

void main()
{
    // the colour comes from a colour picker (sRGB): make it linear first
    vec3 albedo = pow(objectColor, vec3(2.2));

    vec3 ambient = ambientStrength * lightColor;

    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 diffuse = max(dot(n, l), 0.0) * lightColor;

    // two light contributions -> take their mean
    vec3 result = (ambient + diffuse) / 2.0 * albedo;
    FragColor = vec4(result, 1.0);
}
