#version 330 core
out vec4 FragColor;
in vec2 Mixed;
in vec2 Reversed;
uniform sampler2D diffuseMap;
void main()
{
    vec4 c = texture(diffuseMap, Mixed); // EXPECT: warning@:14 texture-coordinates "texture() samples at 'Mixed', which the vertex shader writes from 'aPos' (positions) and 'aNormal' (normals), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write Mixed = aTexCoords"
    FragColor = c * texture(diffuseMap, Reversed); // EXPECT: warning@:21 texture-coordinates "texture() samples at 'Reversed', which the vertex shader writes from 'aNormal' (normals) and 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write Reversed = aTexCoords"
}
