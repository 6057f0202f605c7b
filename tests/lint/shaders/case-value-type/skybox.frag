#version 330 core
// A cube-map sampler: a case can give textures only to sampler2D uniforms (fires_cube.yaml).
in vec2 TexCoords;
out vec4 FragColor;
uniform samplerCube sky;
void main()
{
    FragColor = texture(sky, vec3(TexCoords, 1.0));
}
