#version 330 core
layout (triangles) in;
layout (triangle_strip, max_vertices = 3) out;
in vec3 vPos[];
out vec3 gPos;
uniform float explodeScale;
uniform vec3 wireColor;
void main()
{
    vec3 n = normalize(cross(vPos[1] - vPos[0], vPos[2] - vPos[0]));
    for (int i = 0; i < 3; ++i) {
        gPos = vPos[i];
        gl_Position = gl_in[i].gl_Position + vec4(n * explodeScale, 0.0);
        EmitVertex();
    }
    EndPrimitive();
}
