#version 300 es
// An ES version is a version.
precision mediump float;
in vec3 vColor;
out vec4 FragColor;
void main()
{
    FragColor = vec4(vColor, 1.0);
}
