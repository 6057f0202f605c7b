layout (location = 0) in vec3 aPos; // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'", error compile
out vec3 vColor;
void main()
{
    vColor = aPos;
    gl_Position = vec4(aPos, 1.0);
}
