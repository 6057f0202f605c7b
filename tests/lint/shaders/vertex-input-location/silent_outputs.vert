#version 410 core
// Locations on outputs (and on the fragment shader's input and output) are another
// interface: only vertex inputs are fed by the cube.
layout (location = 0) in vec3 aPos;
layout (location = 3) out vec3 vColor;
void main()
{
    vColor = aPos + 0.5;
    gl_Position = vec4(aPos, 1.0);
}
