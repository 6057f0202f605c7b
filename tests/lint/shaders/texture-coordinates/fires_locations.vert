#version 330 core
// What an input is follows its location (what the cube feeds there), not its name:
// 'vertex' at 0 holds positions, and aTexCoords declared at 1 reads the normals.
layout (location = 0) in vec3 vertex;
layout (location = 1) in vec2 aTexCoords; // EXPECT: warning@:31 vertex-input-location "'aTexCoords' is at location 1, where the cube feeds normals (texture coordinates are at 2): use layout (location = 2)"
out vec2 ObjectUV; // EXPECT: note@:10 texture-coordinates "vertex output 'ObjectUV' is declared here"
out vec2 TexCoords; // EXPECT: note@:10 texture-coordinates "vertex output 'TexCoords' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    ObjectUV = vertex.xy * 0.5 + 0.5;
    TexCoords = aTexCoords;
    gl_Position = projection * view * model * vec4(vertex, 1.0);
}
