#version 330 core
// Positions and texture coordinates swapped; the normals are right.
layout (location = 2) in vec3 aPosition; // EXPECT: warning@:31 vertex-input-location "'aPosition' is at location 2, where the cube feeds texture coordinates (positions are at 0): use layout (location = 0)"
layout (location = 1) in vec3 aNormal;
layout (location = 0) in vec2 aTexCoord; // EXPECT: warning@:31 vertex-input-location "'aTexCoord' is at location 0, where the cube feeds positions (texture coordinates are at 2): use layout (location = 2)"
out vec3 vColor;
void main()
{
    vColor = aNormal + vec3(aTexCoord, 0.0);
    gl_Position = vec4(aPosition, 1.0);
}
