#version 330 core
// The textured cube's fragment shader: samples diffuseMap at the coordinates passed on.
in vec2 TexCoords;
out vec4 FragColor;
uniform sampler2D diffuseMap;
void main()
{
    FragColor = texture(diffuseMap, TexCoords);
}
