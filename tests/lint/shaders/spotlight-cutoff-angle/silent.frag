#version 330 core
// The chapters' spotlight: cosines compared with cosines.
out vec4 FragColor;
in vec3 FragPos;
struct Light { vec3 position; vec3 direction; float cutOff; float outerCutOff; vec3 diffuse; };
uniform Light light;
void main()
{
    vec3 lightDir = normalize(light.position - FragPos);
    float theta = dot(lightDir, normalize(-light.direction));
    float epsilon = light.cutOff - light.outerCutOff;
    float intensity = clamp((theta - light.outerCutOff) / epsilon, 0.0, 1.0);
    vec3 color = light.diffuse * intensity;
    if (theta > cos(radians(30.0)))
        color *= 0.5;
    float angle = acos(theta);
    if (angle < radians(45.0))
        color *= 2.0;
    float brightness = dot(color, vec3(0.2126, 0.7152, 0.0722));  // a luminance, not a cosine
    if (brightness > 500.0)
        color *= 0.25;
    FragColor = vec4(color, 1.0);
}
