/* #version 330 core */ /* EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'" */
// Commented out with a block comment.
attribute vec3 aPos;
void main()
{
    gl_Position = vec4(aPos, 1.0);
}
