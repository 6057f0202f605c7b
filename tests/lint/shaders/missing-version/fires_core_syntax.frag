in vec3 vColor; // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'", error compile
out vec4 FragColor; // EXPECT: error compile
// Written for 3.30 core but without #version: as 1.10, in/out are errors that do not name the cause.
void main()
{
    FragColor = vec4(vColor, 1.0);
}
