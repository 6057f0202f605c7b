#version 330 core
// Other spellings of the three attributes (a prefix, another case, singular) are recognised.
layout (location = 7) in vec3 inPosition; // EXPECT: warning@:31 vertex-input-location "'inPosition' is at location 7, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 0)"
layout (location = 15) in vec3 vertexNormal; // EXPECT: warning@:32 vertex-input-location "'vertexNormal' is at location 15, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 1)"
layout (location = 8) in vec2 in_texcoord; // EXPECT: warning@:31 vertex-input-location "'in_texcoord' is at location 8, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
out vec3 vColor;
void main()
{
    vColor = vertexNormal + vec3(in_texcoord, 0.0);
    gl_Position = vec4(inPosition, 1.0);
}
