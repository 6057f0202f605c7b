#version 330 core
// A spotlight's cosine against angles: degrees, radians(), acos().
out vec4 FragColor;
in vec3 FragPos;
struct Light { vec3 position; vec3 direction; float cutOff; vec3 diffuse; };
uniform Light light;
void main()
{
    vec3 lightDir = normalize(light.position - FragPos);
    float theta = dot(lightDir, normalize(-light.direction));
    float inner = radians(12.5);
    vec3 color = vec3(0.0);
    if (theta > 12.5) // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
        color += light.diffuse;
    if (theta > inner) // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with 'inner', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
        color += light.diffuse;
    float angle = acos(theta);
    if (angle < light.cutOff) // EXPECT: warning@:15 spotlight-cutoff-angle "'light.cutOff' is a cosine but is compared with 'angle', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
        color += light.diffuse;
    float fade = clamp((theta - radians(17.5)) / 0.05, 0.0, 1.0); // EXPECT: warning@:31 spotlight-cutoff-angle "'radians(...)', an angle, is subtracted from 'theta', a cosine: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
    FragColor = vec4(color * fade, 1.0);
}
