#version 300 es
// OpenGL ES 3.00 removed the ES 1.00 names too; ES has no core profile to name.
precision mediump float;
in vec2 vUv;
uniform sampler2D map;
uniform samplerCube env;
void main()
{
    gl_FragColor = texture2D(map, vUv) + textureCube(env, vec3(vUv, 1.0)); // EXPECT: error compile, warning@:5 deprecated-builtin "'gl_FragColor' is not part of GLSL ES 3.00: declare 'out vec4 FragColor;' and write that", error compile, warning@:20 deprecated-builtin "'texture2D' is not part of GLSL ES 3.00: use texture()", error compile, warning@:42 deprecated-builtin "'textureCube' is not part of GLSL ES 3.00: use texture()"
}
