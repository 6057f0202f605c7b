// A byte-order mark at the start of a file without #version. EXPECT: error@:1 compile "a UTF-8 byte-order mark (the bytes EF BB BF) starts the file: glslang", note@:1 missing-version "no #version directive"
varying vec3 vColor;
void main()
{
    gl_FragColor = vec4(vColor, 1.0);
}
