#extension GL_ARB_compute_shader : require // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'", error@0:0 compile "compute shaders require es profile with version 310 or above, or non-es profile with version 420 or above"
// Compute shaders need GLSL 4.30 (or 4.20 with the extension).
layout (local_size_x = 8, local_size_y = 8) in;
void main()
{
}
