#version 450 core
// A geometry shader of GL_NV_geometry_shader_passthrough passes its layout(passthrough) input
// block on as its output: the fragment shader's block is written.
layout(location = 0) in vec3 aPos;
out gl_PerVertex { vec4 gl_Position; };
out block { vec4 Color; } Out;
void main()
{
    Out.Color = vec4(aPos * 0.5 + 0.5, 1.0);
    gl_Position = vec4(aPos, 1.0);
}
