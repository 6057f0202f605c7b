#version 330 compatibility
// The compatibility profile's 'attribute' with an explicit location is judged like 'in'.
layout (location = 0) in vec3 aPos;
layout (location = 3) attribute vec3 aNormal; // EXPECT: warning@:38 vertex-input-location "'aNormal' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 1)"
out vec3 vColor;
void main()
{
    vColor = aNormal;
    gl_Position = vec4(aPos, 1.0);
}
