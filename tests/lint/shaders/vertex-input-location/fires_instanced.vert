#version 330 core
// Per-instance data the cube does not have: a matrix (locations 3 to 6) and an array.
layout (location = 0) in vec3 aPos;
layout (location = 3) in mat4 aInstanceModel; // EXPECT: warning@:31 vertex-input-location "'aInstanceModel' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
layout (location = 7) in vec3 aInstanceTint[2]; // EXPECT: warning@:31 vertex-input-location "'aInstanceTint' is at location 7, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
out vec3 vColor;
void main()
{
    vColor = aInstanceTint[0] * aInstanceTint[1];
    gl_Position = aInstanceModel * vec4(aPos, 1.0);
}
