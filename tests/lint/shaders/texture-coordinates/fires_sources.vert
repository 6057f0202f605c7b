#version 330 core
// Texture coordinates made from the position or the normal in the ways a vertex shader
// spells it: swizzles, a matrix product, a compound assignment, a helper, a ternary.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec2 Planar; // EXPECT: note@:10 texture-coordinates "vertex output 'Planar' is declared here"
out vec2 FromNormal; // EXPECT: note@:10 texture-coordinates "vertex output 'FromNormal' is declared here"
out vec2 WorldUV; // EXPECT: note@:10 texture-coordinates "vertex output 'WorldUV' is declared here"
out vec2 Accumulated; // EXPECT: note@:10 texture-coordinates "vertex output 'Accumulated' is declared here"
out vec2 FromHelper; // EXPECT: note@:10 texture-coordinates "vertex output 'FromHelper' is declared here"
out vec2 Swapped; // EXPECT: note@:10 texture-coordinates "vertex output 'Swapped' is declared here"
noperspective out vec2 NoPerspective; // EXPECT: note@:24 texture-coordinates "vertex output 'NoPerspective' is declared here"
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform bool swapAxes;
void passCoordinates()
{
    FromHelper = aPos.yz + 0.5;
}
void main()
{
    Planar = aPos.xz + 0.5;
    FromNormal = aNormal.xy * 0.5 + 0.5;
    WorldUV = (model * vec4(aPos, 1.0)).xy;
    Accumulated = vec2(0.5);
    Accumulated += aNormal.yz * 0.5;
    passCoordinates();
    Swapped = swapAxes ? aPos.yx : aPos.xy;
    NoPerspective = aPos.xy * 0.5 + 0.5;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
