#version 330 core
in VS_OUT {
    vec3 FragPos;
} fs_in; // EXPECT: interface-input-not-written
out vec4 FragColor;
void main()
{
    FragColor = vec4(fs_in.FragPos, 1.0);
}
