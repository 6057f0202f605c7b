#version 330 core
in VS_OUT {
    vec3 FragPos;
    vec3 Normal;
    vec2 TexCoords;
} fs_in;
in Shadow { vec4 lightSpacePos; };
out vec4 FragColor;
void main()
{
    FragColor = vec4(fs_in.FragPos + fs_in.Normal, 1.0);
}
