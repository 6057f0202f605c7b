#pragma optimize(off) // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'"
// A #pragma is no #version.
varying vec3 vColor;
void main()
{
    gl_FragColor = vec4(vColor, 1.0);
}
