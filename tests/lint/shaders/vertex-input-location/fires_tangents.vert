#version 330 core
// A normal-mapping shader on the cube: it has no tangents, and these names say no cube
// attribute, so there is no location to suggest.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 3) in vec3 aTangent; // EXPECT: warning@:31 vertex-input-location "'aTangent' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
layout (location = 4) in vec3 aBitangent; // EXPECT: warning@:31 vertex-input-location "'aBitangent' is at location 4, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
out vec3 vColor;
void main()
{
    vColor = cross(aTangent, aBitangent) + aNormal;
    gl_Position = vec4(aPos, 1.0);
}
