#version // EXPECT: note@:1 missing-version "#version has no version number: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); write the version the file is written for, e.g. '#version 330 core'", error compile "'#version': must be followed by version number", error compile "'#version': must occur first in shader"
// The directive without its number: glslang rejects it; the file is checked as 1.10.
varying vec3 vColor;
void main()
{
    gl_FragColor = vec4(vColor, 1.0);
}
