#version 410 core
// A tessellation control shader with its version.
layout (vertices = 3) out;
void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    gl_TessLevelOuter[gl_InvocationID] = 4.0;
    gl_TessLevelInner[0] = 4.0;
}
