#version 330 core
// Array elements by index, an array of matrices, a non-square matrix and samplers (one a
// struct member), for fires_elements.yaml, fires_samplers.yaml and silent_special.yaml.
in vec2 TexCoords;
out vec4 FragColor;
struct Material { vec3 diffuse; float shininess; sampler2D map; };
uniform Material material;
uniform float weights[3];
uniform int count;
uniform mat4 bones[2];
uniform mat2x3 warp;
uniform sampler2D tex;
uniform vec3 tint;
uniform mat3 basis;
uniform bvec2 mask;
void main()
{
    vec3 c = material.diffuse * material.shininess * texture(material.map, TexCoords).rgb;
    c *= weights[0] + weights[1] + weights[2] + float(count);
    c += (bones[0] * bones[1] * vec4(tint, 1.0)).xyz + warp * TexCoords + basis * tint;
    if (mask.x || mask.y) c *= texture(tex, TexCoords).rgb;
    FragColor = vec4(c, 1.0);
}
