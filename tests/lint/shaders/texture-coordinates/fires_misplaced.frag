#version 330 core
out vec4 FragColor;
in vec2 texCoord;
uniform sampler2D dudvMap;
uniform sampler2D waterMap;
uniform float move;
void main()
{
    vec2 distortion = texture(dudvMap, vec2(texCoord.x + move, texCoord.y)).rg * 0.1; // EXPECT: warning@:23 texture-coordinates "texture() samples at 'texCoord', which the vertex shader writes from 'aTexCoord' (normals), not from the cube's texture coordinates: 'aTexCoord' is at location 1, where the cube feeds normals: declare it at layout (location = 2)"
    vec2 distorted = texCoord + distortion;
    FragColor = texture(waterMap, distorted);
}
