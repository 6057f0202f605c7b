#version 120
// GLSL 1.20 (fires_legacy.*): varyings are the outputs.
attribute vec3 aPos;
varying vec3 vColor;
varying vec2 vUv; // EXPECT: warning@:14 unused-vertex-output "vertex output 'vUv' is never read by the fragment shader (it declares the input but does not use it)"
varying float vFog; // EXPECT: warning@:15 unused-vertex-output "vertex output 'vFog' is never read by the fragment shader"
void main()
{
    vColor = aPos;
    vUv = aPos.xy;
    vFog = aPos.z;
    gl_Position = vec4(aPos, 1.0);
}
