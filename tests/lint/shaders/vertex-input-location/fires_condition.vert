#version 330 core
// Read only in a condition: the flag is 0 at every vertex, so the branch never runs.
layout (location = 0) in vec3 aPos;
layout (location = 3) in float aSelected; // EXPECT: warning@:32 vertex-input-location "'aSelected' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
out vec3 vColor;
void main()
{
    vColor = vec3(0.2);
    if (aSelected > 0.5)
        vColor = vec3(1.0, 1.0, 0.0);
    gl_Position = vec4(aPos, 1.0);
}
