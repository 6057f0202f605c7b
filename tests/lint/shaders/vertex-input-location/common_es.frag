#version 300 es
// The ES 3.00 cases' fragment shader.
precision mediump float;
in vec3 vColor;
out vec4 FragColor;
void main()
{
    FragColor = vec4(vColor, 1.0);
}
