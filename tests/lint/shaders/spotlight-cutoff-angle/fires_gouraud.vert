#version 330 core
// A spotlight lit per vertex (Gouraud), its light in a uniform block: the vertex stage is
// checked the same way.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 LightingColor;
layout (std140) uniform Spot { vec4 position; vec4 direction; float cutOff; float outerCutOff; } spot;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    vec3 pos = vec3(model * vec4(aPos, 1.0));
    vec3 norm = normalize(mat3(transpose(inverse(model))) * aNormal);
    vec3 lightDir = normalize(spot.position.xyz - pos);
    float theta = dot(lightDir, normalize(-spot.direction.xyz));
    float lit = max(dot(norm, lightDir), 0.0);
    if (theta < 12.5) // EXPECT: warning@:15 spotlight-cutoff-angle "'theta' is a cosine but is compared with '12.5', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
        lit = 0.0;
    if (acos(theta) > spot.outerCutOff) // EXPECT: warning@:21 spotlight-cutoff-angle "'spot.outerCutOff' is a cosine but is compared with 'acos(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
        lit = 0.0;
    if (spot.cutOff > radians(30.0)) // EXPECT: warning@:21 spotlight-cutoff-angle "'spot.cutOff' is a cosine but is compared with 'radians(...)', an angle: compare cosines (theta > light.cutOff, with cutOff = cos(radians(12.5)) set by the program), not degrees or radians"
        lit *= 0.5;
    LightingColor = vec3(lit);
    gl_Position = projection * view * vec4(pos, 1.0);
}
