#version 120
// A GLSL 1.20 vertex shader: attribute and varying are its only interface words.
attribute vec4 aPosition;
attribute vec3 aColor;
varying vec3 vColor;
uniform mat4 mvp;
void main()
{
    vColor = aColor;
    gl_Position = mvp * aPosition;
}
