attribute vec3 aPos; // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'"
varying vec3 vColor;
// Its fragment shader has a #version and this file has none: only this one is reported.
void main()
{
    vColor = aPos * 0.5 + 0.5;
    gl_Position = vec4(aPos, 1.0);
}
