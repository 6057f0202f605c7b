#version 330 core
// The last part of a name that says anything decides: aNormalMapTexCoords are texture
// coordinates (of a normal map), so at the normals' location they are told location 2, not 1;
// aTexCoordsNormal is a normal; a stage or space after the word says nothing (Normal_VS_in).
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec2 aNormalMapTexCoords; // EXPECT: warning@:31 vertex-input-location "'aNormalMapTexCoords' is at location 1, where the cube feeds normals (texture coordinates are at 2): use layout (location = 2)"
layout (location = 2) in vec3 aTexCoordsNormal; // EXPECT: warning@:31 vertex-input-location "'aTexCoordsNormal' is at location 2, where the cube feeds texture coordinates (normals are at 1): use layout (location = 1)"
layout (location = 4) in vec3 Normal_VS_in; // EXPECT: warning@:31 vertex-input-location "'Normal_VS_in' is at location 4, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 1)"
out vec3 vColor;
void main()
{
    vColor = vec3(aNormalMapTexCoords, 1.0) + aTexCoordsNormal + Normal_VS_in;
    gl_Position = vec4(aPos, 1.0);
}
