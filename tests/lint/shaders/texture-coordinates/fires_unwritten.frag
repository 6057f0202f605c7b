#version 330 core
out vec4 FragColor;
in vec2 TexCoords; // EXPECT: note@:9 interface-input-not-written "the fragment shader's input 'TexCoords' is declared here"
in vec2 DetailCoords; // EXPECT: note@:9 interface-input-not-written "the fragment shader's input 'DetailCoords' is declared here"
in vec2 BaseCoords;
struct Material { sampler2D diffuse; sampler2D specular; };
uniform Material material;
vec3 detail()
{
    return texture(material.specular, DetailCoords.st).rgb; // EXPECT: warning@:12 texture-coordinates "texture() samples at 'DetailCoords', which the vertex shader declares but never writes: every fragment reads the same undefined coordinates (one texel everywhere); write DetailCoords = aTexCoords in the vertex shader's main()"
}
void main()
{
    vec3 c = texture(material.diffuse, TexCoords).rgb; // EXPECT: warning@:14 texture-coordinates "texture() samples at 'TexCoords', which the vertex shader declares but never writes: every fragment reads the same undefined coordinates (one texel everywhere); write TexCoords = aTexCoords in the vertex shader's main()"
    c *= texture(material.diffuse, BaseCoords).rgb * detail();
    FragColor = vec4(c, 1.0);
}
