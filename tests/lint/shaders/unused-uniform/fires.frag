#version 330 core
out vec4 FragColor;
uniform vec3 objectColor;
uniform vec3 lightColor; // EXPECT: warning@:14 unused-uniform "uniform 'lightColor' is declared but"
void main()
{
    FragColor = vec4(objectColor, 1.0);
}
