#version 330 core
in vec3 Normal;
in vec3 FragPos;
out vec4 FragColor;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float shininess;
uniform sampler2D albedo;
void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), shininess);
    float d = clamp(dot(norm, lightDir), 0.0, 1.0);
    float rim = pow(d, 2.0) + pow(abs(norm.x), 3.0) + pow(2.0, shininess);
    vec3 gamma = pow(texture(albedo, FragPos.xy).rgb, vec3(2.2));
    float sq = pow(dot(norm, norm), 0.5);
    FragColor = vec4(vec3(spec + rim + sq) * gamma, 1.0);
}
