#version 330 core
// Multiple lights: a CalcSpotLight() helper and an array of spotlights, each testing the
// cone against an angle.
#define NR_SPOT_LIGHTS 2
out vec4 FragColor;
in vec3 FragPos;
in vec3 Normal;
struct SpotLight { vec3 position; vec3 direction; float cutOff; float outerCutOff; vec3 diffuse; };
uniform SpotLight spotLight;
uniform SpotLight spotLights[NR_SPOT_LIGHTS];
vec3 CalcSpotLight(SpotLight light, vec3 normal, vec3 fragPos)
{
    vec3 lightDir = normalize(light.position - fragPos);
    float diff = max(dot(normal, lightDir), 0.0);
    float theta = dot(lightDir, normalize(-light.direction));
    float outer = radians(17.5);
    float intensity = clamp((theta - light.outerCutOff) / (light.cutOff - light.outerCutOff), 0.0, 1.0);
    if (theta < outer) // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with 'outer', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
        return vec3(0.0);
    return light.diffuse * diff * intensity;
}
// A boolean helper: acos() turns the cosine into an angle, then meets the cosine cut-off.
bool insideCone(SpotLight light, vec3 fragPos)
{
    float angle = acos(dot(normalize(light.position - fragPos), normalize(-light.direction)));
    return angle <= light.cutOff; // EXPECT: warning@:18 spotlight-cutoff-angle "'light.cutOff' is a cosine but is compared with 'angle', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
}
void main()
{
    vec3 norm = normalize(Normal);
    vec3 result = CalcSpotLight(spotLight, norm, FragPos);
    if (!insideCone(spotLight, FragPos))
        result *= 0.5;
    for (int i = 0; i < NR_SPOT_LIGHTS; i++) {
        vec3 lightDir = normalize(spotLights[i].position - FragPos);
        float theta = dot(lightDir, normalize(-spotLights[i].direction));
        if (theta > 12.5) // EXPECT: warning@:19 spotlight-cutoff-angle "'theta' is a cosine but is compared with '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
            result += spotLights[i].diffuse * max(dot(norm, lightDir), 0.0);
        float cone = radians(20.0) - theta; // EXPECT: warning@:36 spotlight-cutoff-angle "'theta' is a cosine but is subtracted from 'radians(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
        result *= clamp(cone, 0.0, 1.0);
    }
    FragColor = vec4(result, 1.0);
}
