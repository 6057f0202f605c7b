#version 330 core
in vec3 vColor;
out vec4 FragColor;
uniform vec3 tint; // EXPECT: warning@:14 unused-uniform "uniform 'tint' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform mat4 mvp;  // the vertex shader reads this uniform: used
void main()
{
    FragColor = vec4(vColor, 1.0);
}
