#version 330 core
out vec4 FragColor;
uniform vec3 objectColor;
uniform vec3 rimColor;
vec3 rim()
{
    return rimColor;
}
vec3 shade()
{
    return objectColor + rim();
}
void main()
{
    FragColor = vec4(shade(), 1.0);
}
