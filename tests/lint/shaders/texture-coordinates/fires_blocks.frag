#version 330 core
out vec4 FragColor;
in VS_OUT {
    vec2 uv;
    vec2 planar;
    vec2 never;
} fs_in;
uniform sampler2D diffuseMap;
void main()
{
    vec4 c = texture(diffuseMap, fs_in.uv);
    c *= texture(diffuseMap, fs_in.planar); // EXPECT: warning@:10 texture-coordinates "texture() samples at 'fs_in.planar', which the vertex shader writes from 'aPos' (positions), not from the cube's texture coordinates: read layout (location = 2) in vec2 aTexCoords and write vs_out.planar = aTexCoords"
    FragColor = c * texture(diffuseMap, fs_in.never.st); // EXPECT: warning@:21 texture-coordinates "texture() samples at 'fs_in.never', which the vertex shader declares but never writes: every fragment reads the same undefined coordinates (one texel everywhere); write vs_out.never = aTexCoords in the vertex shader's main()"
}
