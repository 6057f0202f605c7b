varying vec3 vColor; // EXPECT: note@:1 missing-version "no #version directive: checked as GLSL 1.10, what desktop drivers compile it as (set default-version in .shadercheck-lint.yaml or give --default-version to check it as another); start the file with the version it is written for, e.g. '#version 330 core'"
// A missing ';' (line 5): missing-version reads tokens, so it still runs where the parser stops.
void main()
{
    vec3 c = vColor * 0.5
    gl_FragColor = vec4(c, 1.0); // EXPECT: error compile, note@:5 syntax
}
