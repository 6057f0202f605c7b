#version 330 core
// cause: specular
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

in vec3 Normal;
uniform vec3 lightPos;
in vec3 FragPos;
uniform vec3 viewPos;

void main()
{
    vec3 norm     = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir  = normalize(viewPos - FragPos);

    float diff = max(dot(norm, lightDir), 0.0);

    vec3 color = 0.1 * lightColor;          // ambient
    color += diff * lightColor;             // diffuse

    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), 32);
    // no highlight where the light does not reach
    color += 0.5 * spec * diff * lightColor;

    color *= objectColor;
    FragColor = vec4(color, 1.0);
}
