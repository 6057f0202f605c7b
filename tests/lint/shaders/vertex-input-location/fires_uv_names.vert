#version 330 core
// Texture coordinates named the short ways (aUV, aTex, inUV, uv0) at locations that do not
// feed them: each is recognised as texture coordinates and told location 2.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec2 aUV; // EXPECT: warning@:31 vertex-input-location "'aUV' is at location 1, where the cube feeds normals (texture coordinates are at 2): use layout (location = 2)"
layout (location = 3) in vec2 aTex; // EXPECT: warning@:31 vertex-input-location "'aTex' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
layout (location = 4) in vec2 inUV; // EXPECT: warning@:31 vertex-input-location "'inUV' is at location 4, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
layout (location = 5) in vec2 uv0; // EXPECT: warning@:31 vertex-input-location "'uv0' is at location 5, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
out vec3 vColor;
void main()
{
    vColor = vec3(aUV + aTex + inUV + uv0, 1.0);
    gl_Position = vec4(aPos, 1.0);
}
