uniform vec3 lightPos;
uniform vec3 viewPos;

float specular(vec3 norm, vec3 fragPos)
{
    vec3 lightDir = normalize(lightPos - fragPos);
    vec3 viewDir = normalize(viewPos - fragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    return pow(dot(viewDir, reflectDir), 32.0);
}
