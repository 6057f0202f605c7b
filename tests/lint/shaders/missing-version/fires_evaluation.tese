layout (triangles, equal_spacing, ccw) in; // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'", error@0:0 compile "tessellation shaders require es profile with version 310 or non-es profile with version 150 or above"
// Tessellation needs GLSL 4.00.
void main()
{
    gl_Position = gl_TessCoord.x * gl_in[0].gl_Position + gl_TessCoord.y * gl_in[1].gl_Position +
                  gl_TessCoord.z * gl_in[2].gl_Position;
}
