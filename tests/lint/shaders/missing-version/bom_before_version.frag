#version 330 core // EXPECT: error@:1 compile "a UTF-8 byte-order mark (the bytes EF BB BF) precedes '#version': glslang ('unexpected token') and Mesa reject the shader there; save the file as UTF-8 without a BOM"
// A byte-order mark (an editor's "UTF-8 with BOM") before #version: the directive is there,
// so missing-version is silent; the one compile error names the mark (not glslang's cascade).
out vec4 FragColor;
void main()
{
    FragColor = vec4(1.0);
}
