#version 120
// GLSL 1.20: the inputs are `attribute`s and the outputs `varying`s, sampled with texture2D().
attribute vec3 aPos;
attribute vec2 aTexCoords;
varying vec2 vUV; // EXPECT: note@:14 texture-coordinates "vertex output 'vUV' is declared here"
varying vec2 vDetail; // EXPECT: error@:14 interface-input-not-written "vertex shader output 'vDetail' is read by the fragment shader but the vertex shader never writes it", note@:14 texture-coordinates "vertex output 'vDetail' is declared here"
varying vec2 vBase;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main()
{
    vUV = aPos.xy;
    vBase = aTexCoords;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
