#version 330 core
out vec4 FragColor;
in vec3 FragPos;
in vec3 Normal;
in vec3 Planar;
in vec2 Shared;
uniform sampler2D diffuseMap;
uniform vec3 lightPos;
void main()
{
    vec3 c = texture(diffuseMap, FragPos.xy).rgb; // EXPECT: warning@:14 texture-coordinates "texture() samples at 'FragPos', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: 'FragPos' is a vec3 that is read for more than texture coordinates: keep it, and pass the cube's texture coordinates on in a vec2 of their own (read layout (location = 2) in vec2 aTexCoords, declare out vec2 TexCoords, write TexCoords = aTexCoords and sample at TexCoords)"
    c *= texture(diffuseMap, Planar.xz).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'Planar', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: 'Planar' is a vec3: pass the cube's texture coordinates on in a vec2 instead (read layout (location = 2) in vec2 aTexCoords, declare out vec2 TexCoords, write TexCoords = aTexCoords and sample at TexCoords)"
    c *= texture(diffuseMap, Shared).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'Shared', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: 'Shared' is read for more than texture coordinates: keep it, and pass the cube's texture coordinates on in a vec2 of their own (read layout (location = 2) in vec2 aTexCoords, declare out vec2 TexCoords, write TexCoords = aTexCoords and sample at TexCoords)"
    float diff = max(dot(normalize(Normal), normalize(lightPos - FragPos)), 0.0);
    FragColor = vec4(c * diff * Shared.x, 1.0);
}
