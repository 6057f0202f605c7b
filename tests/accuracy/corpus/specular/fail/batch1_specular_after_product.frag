#version 330 core
// cause: output
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;
uniform vec3 viewPos;

in vec3 Normal;
in vec3 FragPos;

void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);

    vec3 ambient  = 0.1 * lightColor;
    vec3 diffuse  = max(dot(norm, lightDir), 0.0) * lightColor;
    vec3 specular = 0.5 * pow(max(dot(viewDir, reflectDir), 0.0), 32) * lightColor;

    // highlight is white, so do not tint it with the object colour
    vec3 result = (ambient + diffuse) * objectColor
                + specular;
    FragColor = vec4(result, 1.0);
}
