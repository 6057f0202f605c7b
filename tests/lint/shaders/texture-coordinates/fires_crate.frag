#version 330 core
out vec4 FragColor;
in vec3 Normal;
in vec2 TexCoords;
uniform sampler2D crate;
uniform bool lit;
void main()
{
    vec3 c = vec3(0.1);
    if (lit)
        c = texture(crate, TexCoords).rgb * max(normalize(Normal).y, 0.2); // EXPECT: warning@:13 texture-coordinates "texture() samples at 'TexCoords', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write TexCoords = aTexCoords"
    FragColor = vec4(c, 1.0);
}
