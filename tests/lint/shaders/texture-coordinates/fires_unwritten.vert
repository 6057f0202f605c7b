#version 330 core
// Outputs the fragment shader samples at but main() never writes: one assigned only in a
// helper nobody calls, one whose assignment went to another output.
layout (location = 0) in vec3 aPos;
layout (location = 2) in vec2 aTexCoords;
out vec2 TexCoords; // EXPECT: error@:10 interface-input-not-written "vertex shader output 'TexCoords' is read by the fragment shader but the vertex shader never writes it", note@:10 texture-coordinates "vertex output 'TexCoords' is declared here"
out vec2 DetailCoords; // EXPECT: error@:10 interface-input-not-written "vertex shader output 'DetailCoords' is read by the fragment shader but the vertex shader never writes it", note@:10 texture-coordinates "vertex output 'DetailCoords' is declared here"
out vec2 BaseCoords;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void passTexCoords()
{
    TexCoords = aTexCoords;
}
void main()
{
    BaseCoords = aTexCoords;
    BaseCoords *= 4.0; // meant for DetailCoords
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
