#version 330 core
in VS_OUT {
    vec3 FragPos;
    vec2 TexCoord;
} fs_in;
out vec4 FragColor;
void main()
{
    FragColor = vec4(fs_in.FragPos + vec3(fs_in.TexCoord, 0.0), 1.0);
}
