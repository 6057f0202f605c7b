#version 330 core
layout (triangles) in;
layout (line_strip, max_vertices = 2) out;
in vec3 vNormal[];
out vec3 gColor;
out float gEdge; // EXPECT: warning@:11 unused-vertex-output "geometry output 'gEdge' is never read by the fragment shader (it declares the input but does not use it)"
void main()
{
    gColor = vNormal[0];
    gEdge = 0.0;
    gl_Position = gl_in[0].gl_Position;
    EmitVertex();
    gEdge = 1.0;
    gl_Position = gl_in[0].gl_Position + vec4(vNormal[0], 0.0);
    EmitVertex();
    EndPrimitive();
}
