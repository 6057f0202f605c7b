#version 330 core
out vec4 FragColor;
in vec2 ObjectUV;
in vec2 TexCoords;
uniform sampler2D diffuseMap;
void main()
{
    vec4 base = texture(diffuseMap, ObjectUV); // EXPECT: warning@:17 texture-coordinates "texture() samples at 'ObjectUV', which the vertex shader writes from 'vertex' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write ObjectUV = aTexCoords"
    vec4 mask = texture(diffuseMap, TexCoords); // EXPECT: warning@:17 texture-coordinates "texture() samples at 'TexCoords', which the vertex shader writes from 'aTexCoords' (normals), not from the cube's texture coordinates: 'aTexCoords' is at location 1, where the cube feeds normals: declare it at layout (location = 2)"
    FragColor = base * mask;
}
