#version 100
// ES 1.00 spelled out: gl_FragColor and texture2D are its own.
precision mediump float;
varying vec2 vUv;
uniform sampler2D uTexture;
void main()
{
    gl_FragColor = texture2D(uTexture, vUv);
}
