#version 330 core
// Not a cosine against an angle: a squared distance (dot(v, v)) against a range; a cut-off
// whose name says "angle" (cutoffAngle, radians here) against acos(); one whose name gives its
// unit (cutOffRad) against acos(); and a cosine kept in a member named as an angle
// (angleOuterCone: "assuming they are passed as cos(angle)", as public code has it).
out vec4 FragColor;
in vec3 FragPos;
struct Light { vec3 position; vec3 direction; float cutOffRad; float angleOuterCone; vec3 diffuse; };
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
    if (theta < light.angleOuterCone) lit = 0.0;
    FragColor = vec4(light.diffuse * lit, 1.0);
}
