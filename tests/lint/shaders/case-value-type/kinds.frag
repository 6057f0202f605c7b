#version 330 core
in vec2 TexCoords;
in vec3 Tint;
out vec4 FragColor;
struct Material { vec3 diffuse; float shininess; sampler2D map; };
struct Light { vec3 position; vec3 direction; float cutOff; };
uniform Material material;
uniform Light light;
uniform Light lamps[2];
uniform float weights[3];
uniform vec4 tint4;
uniform mat2 rot;
uniform mat3 basis;
uniform ivec2 cells;
uniform ivec3 steps;
uniform int count;
uniform uint seed;
uniform uvec2 range;
uniform bool useMap;
uniform bvec2 mask;
uniform bvec3 channels;
uniform sampler2D detail;
uniform vec3 spare;     // NOLINT(unused-uniform): declared, never read, so GL drops it
void main()
{
    vec3 c = material.diffuse * material.shininess * texture(material.map, TexCoords).rgb;
    c += light.position + light.direction * light.cutOff;
    for (int i = 0; i < 2; ++i) c += lamps[i].position + lamps[i].direction * lamps[i].cutOff;
    c *= weights[0] + weights[1] + weights[2];
    c += tint4.rgb + vec3(rot * TexCoords, 0.0) + basis * Tint;
    c += vec3(cells, 1.0) + vec3(steps) + float(count) + float(seed) + vec3(range, 0.0);
    if (useMap) c *= texture(detail, TexCoords).rgb;
    if (mask.x && mask.y) c = vec3(channels);
    FragColor = vec4(c, 1.0);
}
