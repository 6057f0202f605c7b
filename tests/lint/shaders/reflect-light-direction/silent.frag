#version 330 core
// The incident direction the right way round, or something the rule cannot tell.
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;
uniform vec3 lightPos;
uniform vec3 cameraPos;
struct Light { vec3 position; vec3 direction; };
uniform Light light;
uniform vec3 LightDir;  // towards the light: the diffuse term dots with it as it is

vec3 any_dir(vec3 a, vec3 b) { return normalize(a - b); }

void main()
{
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 r1 = reflect(-lightDir, norm);
    vec3 r2 = reflect(FragPos - lightPos, norm);
    vec3 r3 = reflect(light.direction, norm);
    vec3 I = normalize(FragPos - cameraPos);
    vec3 r4 = reflect(I, norm);
    vec3 r5 = reflect(any_dir(lightPos, FragPos), norm);
    vec3 mixed = lightDir;
    mixed = -lightDir;
    vec3 r6 = reflect(mixed, norm);
    vec3 r7 = reflect(normalize(lightPos - cameraPos), norm);
    vec3 r8 = reflect(-normalize(lightPos - FragPos), norm);
    float diffuse = max(dot(norm, LightDir), 0.0);
    vec3 r9 = reflect(-LightDir.xyz, norm);
    vec3 r10 = -reflect(lightDir, norm);  // the same as reflect(-lightDir, norm)
    FragColor = vec4(r1 + r2 + r3 + r4 + r5 + r6 + r7 + r8 + r9 + r10 + diffuse, 1.0);
}
