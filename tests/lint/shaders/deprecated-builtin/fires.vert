#version 330 core
attribute vec3 aPos; // EXPECT: deprecated-builtin
varying vec3 vColor; // EXPECT: deprecated-builtin
void main()
{
    vColor = aPos;
    gl_Position = vec4(aPos, 1.0);
}
