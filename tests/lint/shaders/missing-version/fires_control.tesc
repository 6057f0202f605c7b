layout (vertices = 3) out; // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'", error@0:0 compile "tessellation shaders require es profile with version 310 or non-es profile with version 150 or above"
// Tessellation needs GLSL 4.00.
void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    gl_TessLevelOuter[gl_InvocationID] = 4.0;
    gl_TessLevelInner[0] = 4.0;
}
