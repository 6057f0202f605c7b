#version 330 core
// Diffuse and specular maps sampled at TexCoords: one finding for the first texture()
// that reads it, not one per sampler.
out vec4 FragColor;
in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;
struct Material { sampler2D diffuse; sampler2D specular; float shininess; };
struct Light { vec3 position; vec3 ambient; vec3 diffuse; vec3 specular; };
uniform Material material;
uniform Light light;
uniform vec3 viewPos;
void main()
{
    vec3 albedo = texture(material.diffuse, TexCoords).rgb; // EXPECT: warning@:19 texture-coordinates "texture() samples at 'TexCoords', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write TexCoords = aTexCoords"
    vec3 mask = texture(material.specular, TexCoords).rgb;
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(light.position - FragPos);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    float diff = max(dot(norm, lightDir), 0.0);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    vec3 color = light.ambient * albedo + light.diffuse * diff * albedo + light.specular * spec * mask;
    FragColor = vec4(color, 1.0);
}
