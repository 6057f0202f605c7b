#version 330 core
// Skinning inputs: an integer input reads (0, 0, 0, 1) as well.
layout (location = 0) in vec3 aPos;
layout (location = 5) in ivec4 aBoneIds; // EXPECT: warning@:32 vertex-input-location "'aBoneIds' is at location 5, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
layout (location = 6) in vec4 aWeights; // EXPECT: warning@:31 vertex-input-location "'aWeights' is at location 6, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
out vec3 vColor;
void main()
{
    vColor = aWeights.xyz * float(aBoneIds.x + 1);
    gl_Position = vec4(aPos, 1.0);
}
