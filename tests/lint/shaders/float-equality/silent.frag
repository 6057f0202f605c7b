#version 330 core
// Flags, keys and sentinels: inputs, uniforms, texels and constants compared with constants,
// and integer comparisons. No finding.
in vec3 Normal;
in vec2 TexCoords;
flat in float materialId;
uniform int mode;
uniform float useTexture;
uniform float alphaCutoff;
uniform sampler2D tex;
uniform sampler2D depthMap;
out vec4 FragColor;

float flag(float x) { return x > 0.5 ? 1.0 : 0.0; }

void main()
{
    vec3 c = vec3(0.0);
    vec4 texel = texture(tex, TexCoords);
    float depth = texture(depthMap, TexCoords).r;
    if (abs(Normal.z - 1.0) < 1e-5) c = vec3(1.0);
    if (mode == 2) c.g = 0.5;
    if (useTexture == 1.0) c = texel.rgb;
    if (materialId == 3.0) c.r = 0.5;
    if (texel.a == 0.0) discard;
    if (depth == 1.0) c.b = 1.0;
    if (alphaCutoff != 0.0) c.g = 0.25;
    if (Normal.z == 1.0) c.r = 0.75;
    if (TexCoords.x == TexCoords.y) c.b = 0.75;
    if (flag(Normal.x) == 1.0) c.g = 0.75;
    if (floor(TexCoords.x * 4.0) == 2.0) c.r = 0.1;
    if (step(0.5, Normal.y) == 1.0) c.b = 0.1;
    if (clamp(Normal.x, 0.0, 1.0) == 0.0) c.g = 0.1;
    if (float(mode) == 1.0) c.r = 0.9;
    const float kHalf = 0.5;
    if (kHalf == 0.5) c.b = 0.9;
    if (int(TexCoords.x * 8.0) == 3) c.g = 0.9;
    if (texel.rgb == vec3(1.0)) c.r = 0.05;
    vec3 hit = vec3(0.0);  // a "was it set" test: a branch assigns it, or it keeps the constant
    if (TexCoords.x > 0.5) hit = vec3(TexCoords * 2.0, 1.0);
    if (hit.x != 0.0 && hit.z != 0.0) c.g = 0.05;
    FragColor = vec4(c, 1.0);
}
