#version 300 es
// attribute and varying are reserved words in ES 3.00 (glslang rejects them).
attribute vec3 position; // EXPECT: error compile, error compile, warning@:1 deprecated-builtin "'attribute' is not part of GLSL ES 3.00: use 'in'"
varying vec2 vUv; // EXPECT: error compile, error compile, warning@:1 deprecated-builtin "'varying' is not part of GLSL ES 3.00: use 'out'"
void main()
{
    vUv = position.xy;
    gl_Position = vec4(position, 1.0);
}
