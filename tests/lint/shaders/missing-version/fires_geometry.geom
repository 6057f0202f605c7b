layout (triangles) in; // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'", error@0:0 compile "geometry shaders require es profile with version 310 or non-es profile with version 150 or above"
layout (triangle_strip, max_vertices = 3) out;
// Geometry shaders need GLSL 1.50: as 1.10, glslang rejects the file.
void main()
{
    for (int i = 0; i < 3; ++i)
    {
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
