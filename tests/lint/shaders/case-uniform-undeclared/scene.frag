#version 330 core
in vec2 TexCoords;
in float Wave;
out vec4 FragColor;
struct Material { sampler2D diffuse; vec3 specular; float shininess; vec3 emission; };
struct Light { vec3 position; vec3 direction; float cutOff; vec3 color; };
uniform Material material;          // emission is a member nothing reads
uniform Light light;
uniform Light pointLights[2];
uniform float weights[3];
uniform sampler2D detailMap;
uniform sampler2D unusedMap;        // NOLINT(unused-uniform): declared, never sampled
uniform Light spare;                // NOLINT(unused-uniform): a whole struct nothing reads
uniform vec3 offset;
uniform vec3 viewPos;
uniform int mode;
uniform bool useBlinn;
uniform uint seed;
void main()
{
    vec3 c = texture(material.diffuse, TexCoords).rgb + material.specular * material.shininess;
    c += light.position + light.direction * light.cutOff + light.color;
    for (int i = 0; i < 2; ++i) c += pointLights[i].position * pointLights[i].color;
    c *= weights[0] + weights[1] + weights[2] + Wave;
    c *= texture(detailMap, TexCoords).rgb + offset + viewPos;
    if (useBlinn) c *= float(mode) + float(seed);
    FragColor = vec4(c, 1.0);
}
