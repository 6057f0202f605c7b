#version 300 es
// OpenGL ES 3.00, with precision qualifiers.
layout (location = 0) in highp vec3 aPos;
layout (location = 3) in mediump vec2 aTexCoords; // EXPECT: warning@:39 vertex-input-location "'aTexCoords' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
out vec3 vColor;
void main()
{
    vColor = vec3(aTexCoords, 0.0);
    gl_Position = vec4(aPos, 1.0);
}
