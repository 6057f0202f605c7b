#version 410 core
layout (triangles, equal_spacing, ccw) in;
layout (location = 0) in vec3 tcPos[];
layout (location = 0) out vec3 tePos;
layout (location = 1) out float teHeight; // EXPECT: warning@:33 unused-vertex-output "tessellation evaluation output 'teHeight' is never read by the fragment shader (it declares the input but does not use it)"
layout (location = 2) out vec3 teBary; // EXPECT: warning@:32 unused-vertex-output "tessellation evaluation output 'teBary' is never read by the fragment shader"
void main()
{
    tePos = gl_TessCoord.x * tcPos[0] + gl_TessCoord.y * tcPos[1] + gl_TessCoord.z * tcPos[2];
    teHeight = tePos.y;
    teBary = gl_TessCoord;
    gl_Position = vec4(tePos, 1.0);
}
