#version 330 core
// Not a cosine against an angle: a squared distance (dot(v, v)) against a range, and cut-offs
// kept as angles, as their names say (cutoffAngle, cutOffRad), against acos().
out vec4 FragColor;
in vec3 FragPos;
struct Light { vec3 position; vec3 direction; float cutOffRad; vec3 diffuse; };
uniform Light light;
uniform vec3 lightPos;
uniform float cutoffAngle; // radians
void main()
{
    vec3 toLight = lightPos - FragPos;
    float lit = dot(toLight, toLight) > 25.0 ? 0.0 : 1.0;
    float theta = dot(normalize(toLight), normalize(-light.direction));
    if (acos(theta) < cutoffAngle) lit += 1.0;
    if (acos(theta) > light.cutOffRad) lit *= 0.5;
    FragColor = vec4(light.diffuse * lit, 1.0);
}
