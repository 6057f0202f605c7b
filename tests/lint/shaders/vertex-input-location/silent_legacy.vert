#version 120
// GLSL 1.20 attributes have no layout: glBindAttribLocation (or GL) places them, not judged.
attribute vec3 aPos;
attribute vec3 aColor;
varying vec3 vColor;
void main()
{
    vColor = aColor;
    gl_Position = vec4(aPos, 1.0);
}
