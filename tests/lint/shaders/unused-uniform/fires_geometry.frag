#version 330 core
in vec3 gPos;
out vec4 FragColor;
uniform vec3 wireColor; // EXPECT: warning@:14 unused-uniform "uniform 'wireColor' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
void main()
{
    FragColor = vec4(gPos, 1.0);
}
