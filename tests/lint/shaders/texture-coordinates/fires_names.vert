#version 330 core
// No layout qualifiers: the lab binds the chapters' names (aPos, aNormal, aTexCoords) to
// the cube's locations, so an input's name says what it holds.
in vec3 aPos;
in vec3 aNormal;
out vec2 TexCoords; // EXPECT: note@:10 texture-coordinates "vertex output 'TexCoords' is declared here"
out vec2 NormalUV; // EXPECT: note@:10 texture-coordinates "vertex output 'NormalUV' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    TexCoords = aPos.xy + vec2(0.5);
    NormalUV = normalize(aNormal).xy * 0.5 + 0.5;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
