#version 330 core
out vec4 FragColor;
in vec2 UV;
in vec2 BaseUV;
uniform sampler2D diffuseMap;
void main()
{
    FragColor = texture(diffuseMap, UV) * texture(diffuseMap, BaseUV); // EXPECT: warning@:17 texture-coordinates "texture() samples at 'UV', which the vertex shader writes from 'vertexPosition' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write UV = aTexCoords"
}
