#define SCALE 0.5 // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'"
#define OFFSET vec3(0.0, 0.0, -1.0)
// Macros first and no #version anywhere.
attribute vec3 aPos;
void main()
{
    gl_Position = vec4(aPos * SCALE + OFFSET, 1.0);
}
