#version 330 core
// The location written in other ways: a macro, hexadecimal, no spaces, on the line above.
#define COLOR_LOCATION 3
layout (location = 0) in vec3 aPos;
layout (location = COLOR_LOCATION) in vec3 aColor; // EXPECT: warning@:44 vertex-input-location "'aColor' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
layout (location = 0x4) in vec2 aTexCoords; // EXPECT: warning@:33 vertex-input-location "'aTexCoords' is at location 4, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
layout(location=9)in vec3 aNormal; // EXPECT: warning@:27 vertex-input-location "'aNormal' is at location 9, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 1)"
layout (location = 10)
    in vec3 aTint; // EXPECT: warning@:13 vertex-input-location "'aTint' is at location 10, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex"
out vec3 vColor;
void main()
{
    vColor = aColor * aTint + aNormal + vec3(aTexCoords, 0.0);
    gl_Position = vec4(aPos, 1.0);
}
