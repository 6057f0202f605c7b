#version 330 core
attribute vec3 aPos; // EXPECT: warning@:1 deprecated-builtin "'attribute' is not part of"
varying vec3 vColor; // EXPECT: warning@:1 deprecated-builtin "'varying' is not part of"
void main()
{
    vColor = aPos;
    gl_Position = vec4(aPos, 1.0);
}
