#version 330 core
// Texture coordinates declared at the normals' location (a water shader's layout): the
// declaration is the mistake, so that is the advice, though the fragment shader reads
// texCoord for more than one lookup.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec2 aTexCoord; // EXPECT: warning@:31 vertex-input-location "'aTexCoord' is at location 1, where the cube feeds normals (texture coordinates are at 2): use layout (location = 2)"
out vec2 texCoord; // EXPECT: note@:10 texture-coordinates "vertex output 'texCoord' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform float tiling;
void main()
{
    texCoord = aTexCoord * tiling;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
