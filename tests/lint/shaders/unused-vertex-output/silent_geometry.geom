#version 330 core
layout (triangles) in;
layout (triangle_strip, max_vertices = 3) out;
in vec3 vNormal[];
in vec3 vColor[];
out vec3 fColor;
void main()
{
    for (int i = 0; i < 3; ++i) {
        fColor = vColor[i] * max(vNormal[i].z, 0.0);
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
