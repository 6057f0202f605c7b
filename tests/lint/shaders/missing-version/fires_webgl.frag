#ifdef GL_ES // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'"
precision mediump float;
#endif
// A WebGL 1 shader: no #version (ES 1.00 there); a desktop driver compiles it as 1.10.
varying vec2 vUv;
uniform sampler2D uTexture;
void main()
{
    gl_FragColor = texture2D(uTexture, vUv);
}
