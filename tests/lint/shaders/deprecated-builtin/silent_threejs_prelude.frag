#version 300 es
// three.js's WebGL 2 prelude: 1.00 names #defined to their 3.00 replacements.
#define varying in
#define texture2D texture
#define gl_FragColor pc_fragColor
precision highp float;
layout(location = 0) out highp vec4 pc_fragColor;
varying vec2 vUv;
uniform sampler2D map;
void main()
{
    gl_FragColor = texture2D(map, vUv);
}
