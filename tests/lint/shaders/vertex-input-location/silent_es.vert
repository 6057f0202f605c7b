#version 300 es
// OpenGL ES 3.00 with precision qualifiers, at the cube's locations.
layout (location = 0) in highp vec3 aPos;
layout (location = 1) in mediump vec3 aNormal;
out vec3 vColor;
void main()
{
    vColor = aNormal;
    gl_Position = vec4(aPos, 1.0);
}
