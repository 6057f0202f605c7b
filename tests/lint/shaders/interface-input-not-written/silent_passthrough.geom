#version 450 core
#extension GL_NV_geometry_shader_passthrough : require
layout(triangles) in;
layout(passthrough) in gl_PerVertex { vec4 gl_Position; } gl_in[];
layout(passthrough) in block { vec4 Color; } In[];
void main()
{
}
