#version 330 core
// All three at the cube's locations, each at another's: the message names what is fed there.
layout (location = 1) in vec3 aPos; // EXPECT: warning@:31 vertex-input-location "'aPos' is at location 1, where the cube feeds normals (positions are at 0): use layout (location = 0)"
layout (location = 2) in vec3 aNormal; // EXPECT: warning@:31 vertex-input-location "'aNormal' is at location 2, where the cube feeds texture coordinates (normals are at 1): use layout (location = 1)"
layout (location = 0) in vec2 aTexCoords; // EXPECT: warning@:31 vertex-input-location "'aTexCoords' is at location 0, where the cube feeds positions (texture coordinates are at 2): use layout (location = 2)"
out vec3 vColor;
void main()
{
    vColor = aNormal + vec3(aTexCoords, 0.0);
    gl_Position = vec4(aPos, 1.0);
}
