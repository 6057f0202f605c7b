#version 330 core
// A per-vertex spotlight with its cut-offs as cosines in constants: a #define, a global
// const and a uniform block member.
#define INNER_COS 0.9763
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 LightingColor;
layout (std140) uniform Spot { vec4 position; vec4 direction; float cutOff; } spot;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
const float outerCutOff = 0.9537;  // cos(radians(17.5))
void main()
{
    vec3 pos = vec3(model * vec4(aPos, 1.0));
    vec3 norm = normalize(mat3(transpose(inverse(model))) * aNormal);
    vec3 lightDir = normalize(spot.position.xyz - pos);
    float theta = dot(lightDir, normalize(-spot.direction.xyz));
    float lit = max(dot(norm, lightDir), 0.0);
    if (theta < outerCutOff) lit = 0.0;                 // a cosine constant
    else if (theta < INNER_COS) lit *= 0.5;             // a cosine #define
    if (theta < spot.cutOff) lit *= 0.5;                // a cosine from the block
    float epsilon = INNER_COS - outerCutOff;            // cosine minus cosine
    lit *= clamp((theta - outerCutOff) / epsilon, 0.0, 1.0);
    LightingColor = vec3(lit);
    gl_Position = projection * view * vec4(pos, 1.0);
}
