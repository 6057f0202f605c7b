#version 330 core
out vec4 FragColor;
in vec3 TexCoords;
uniform samplerCube skybox; // EXPECT: warning@:21 case-uniform-unbound "'skybox' (samplerCube) is used but never given a texture (a case gives textures only to single sampler2D uniforms, so run stops with an error)"
void main()
{
    FragColor = texture(skybox, TexCoords);
}
