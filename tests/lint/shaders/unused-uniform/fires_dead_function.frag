#version 330 core
out vec4 FragColor;
uniform vec3 objectColor;
uniform vec3 rimColor; // EXPECT: warning@:14 unused-uniform "uniform 'rimColor' is declared but"
vec3 rim()
{
    return rimColor;
}
void main()
{
    FragColor = vec4(objectColor, 1.0);
}
