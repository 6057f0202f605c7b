#version 330 core
out vec4 FragColor;
in vec2 TexCoords;
in vec2 NormalUV;
uniform sampler2D diffuseMap;
uniform sampler2D specularMap;
void main()
{
    vec3 c = texture(diffuseMap, TexCoords).rgb; // EXPECT: warning@:14 texture-coordinates "texture() samples at 'TexCoords', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write TexCoords = aTexCoords"
    c += texture(specularMap, NormalUV).rgb; // EXPECT: warning@:10 texture-coordinates "texture() samples at 'NormalUV', which the vertex shader writes from 'aNormal' (normals), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write NormalUV = aTexCoords"
    FragColor = vec4(c, 1.0);
}
