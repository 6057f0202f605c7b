#version 440 core
// GLSL 4.40: a location from a constant expression, and two layout qualifiers (the last wins).
const int kFirstExtra = 2;
layout (location = 0) in vec3 aPos;
layout (location = kFirstExtra + 1) in vec3 aNormal; // EXPECT: warning@:45 vertex-input-location "'aNormal' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 1)"
layout (location = 2) layout (location = 6) in vec2 aTexCoords; // EXPECT: warning@:53 vertex-input-location "'aTexCoords' is at location 6, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
out vec3 vColor;
void main()
{
    vColor = aNormal + vec3(aTexCoords, 0.0);
    gl_Position = vec4(aPos, 1.0);
}
