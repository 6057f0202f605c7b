#version 330 core
// Every location shifted by 3 (as if a per-instance attribute came first): the names say
// where each belongs, so the message says which location to use.
layout (location = 3) in vec3 aPos; // EXPECT: warning@:31 vertex-input-location "'aPos' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 0)"
layout (location = 4) in vec3 aNormal; // EXPECT: warning@:31 vertex-input-location "'aNormal' is at location 4, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 1)"
layout (location = 5) in vec2 aTexCoords; // EXPECT: warning@:31 vertex-input-location "'aTexCoords' is at location 5, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 2)"
out vec3 vColor;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    vColor = aNormal * 0.5 + 0.5 + vec3(aTexCoords, 0.0);
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
