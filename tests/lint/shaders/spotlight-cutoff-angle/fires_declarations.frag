#version 330 core
// Cut-offs found through their declarations: a file-scope const in degrees (its value, not its
// name, says what it is), a member of an anonymous uniform block, a helper's cosine parameter
// (cosTheta), a uniform whose name gives its unit (outerDegrees), and an array element,
// spelled with its index.
out vec4 FragColor;
in vec3 FragPos;
struct SpotLight { vec3 position; vec3 direction; float cutOff; vec3 diffuse; };
#define NR_LIGHTS 2
uniform SpotLight lights[NR_LIGHTS];
uniform Cone { float outerCutOff; };
uniform float outerDegrees;
const float cutOff = 12.5;
float spotFactor(float cosTheta)
{
    return cosTheta > 12.5 ? 1.0 : 0.0; // EXPECT: warning@:21 spotlight-cutoff-angle "'cosTheta' is a cosine but is compared with '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
}
void main()
{
    vec3 lightDir = normalize(lights[0].position - FragPos);
    float theta = dot(lightDir, normalize(-lights[0].direction));
    float lit = spotFactor(theta);
    if (theta > cutOff) lit += 1.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with 'cutOff', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (acos(theta) < outerCutOff) lit += 1.0; // EXPECT: warning@:21 spotlight-cutoff-angle "'outerCutOff' is a cosine but is compared with 'acos(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    if (theta < outerDegrees) lit = 0.0; // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with 'outerDegrees', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    for (int i = 0; i < NR_LIGHTS; ++i)
        if (acos(theta) < lights[i].cutOff) lit += 1.0; // EXPECT: warning@:25 spotlight-cutoff-angle "'lights[i].cutOff' is a cosine but is compared with 'acos(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    FragColor = vec4(lights[0].diffuse * lit, 1.0);
}
