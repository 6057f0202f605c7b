#version 330 core
layout (triangles) in;
layout (triangle_strip, max_vertices = 3) out;
in vec3 vPos[];
out vec3 gPos;
uniform mat4 projection;
uniform float explodeScale; // EXPECT: warning@:15 unused-uniform "uniform 'explodeScale' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform float time; // EXPECT: warning@:15 unused-uniform "uniform 'time' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
// The explode offset was written but never applied: nothing calls it.
vec4 explode(vec4 p, vec3 n) { return p + vec4(n * explodeScale * sin(time), 0.0); }
void main()
{
    for (int i = 0; i < 3; ++i) {
        gPos = vPos[i];
        gl_Position = projection * gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
