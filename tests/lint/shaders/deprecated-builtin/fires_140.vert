#version 140
// GLSL 1.40, the first core version, with the 1.20 vertex interface (paired with fires_140.frag).
attribute vec4 aPosition; // EXPECT: warning@:1 deprecated-builtin "'attribute' is not part of the core profile: use 'in'"
attribute vec3 aNormal; // EXPECT: warning@:1 deprecated-builtin "'attribute' is not part of the core profile: use 'in'"
attribute vec2 aTexCoord; // EXPECT: warning@:1 deprecated-builtin "'attribute' is not part of the core profile: use 'in'"
uniform mat4 mvp;
varying vec3 vNormal; // EXPECT: warning@:1 deprecated-builtin "'varying' is not part of the core profile: use 'out'"
centroid varying vec2 vTexCoord; // EXPECT: warning@:10 deprecated-builtin "'varying' is not part of the core profile: use 'out'"
void main()
{
    vNormal = aNormal;
    vTexCoord = aTexCoord;
    gl_Position = mvp * aPosition;
}
