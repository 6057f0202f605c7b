#version 330 core
// Arrays, an array of structs, a uniform block and a uniform a case may know by another name
// (lightPos, aliased to light.position), for fires_elements.yaml and silent_elements.yaml.
out vec4 FragColor;
struct Material { vec3 diffuse; float shininess; };
struct Light { vec3 position; vec3 color; };
uniform Material material;
uniform float weights[3];
uniform int mode;
uniform Light lights[2];
uniform vec3 lightPos;
layout (std140) uniform Lights { vec3 lightColor; };
void main()
{
    vec3 c = material.diffuse * material.shininess * (weights[0] + weights[1] + weights[2]) * float(mode);
    for (int i = 0; i < 2; ++i) c += lights[i].position * lights[i].color;
    FragColor = vec4(c * lightPos * lightColor, 1.0);
}
