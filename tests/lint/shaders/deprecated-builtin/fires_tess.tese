#version 400 core
// A tessellation evaluation stage displacing along y with the old 2D lookup.
layout(triangles, equal_spacing, ccw) in;
uniform sampler2D displacement;
uniform mat4 mvp;
in vec2 tcUV[];
out vec2 teUV;
void main()
{
    vec2 uv = gl_TessCoord.x * tcUV[0] + gl_TessCoord.y * tcUV[1] + gl_TessCoord.z * tcUV[2];
    vec4 p = gl_TessCoord.x * gl_in[0].gl_Position + gl_TessCoord.y * gl_in[1].gl_Position +
             gl_TessCoord.z * gl_in[2].gl_Position;
    p.y += texture2D(displacement, uv).r; // EXPECT: warning@:12 deprecated-builtin "'texture2D' is not part of the core profile: use texture()"
    teUV = uv;
    gl_Position = mvp * p;
}
