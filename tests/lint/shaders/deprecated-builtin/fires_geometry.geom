#version 150 core
// A geometry stage that displaces each vertex by a height map (the old lookup's fix is stage-neutral).
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
uniform sampler2D heightMap;
in vec2 vUV[];
out vec2 gUV;
void main()
{
    for (int i = 0; i < 3; ++i) {
        float h = texture2DLod(heightMap, vUV[i], 0.0).r; // EXPECT: warning@:19 deprecated-builtin "'texture2DLod' is not part of the core profile: use textureLod()"
        gUV = vUV[i];
        gl_Position = gl_in[i].gl_Position + vec4(0.0, h, 0.0, 0.0);
        EmitVertex();
    }
    EndPrimitive();
}
