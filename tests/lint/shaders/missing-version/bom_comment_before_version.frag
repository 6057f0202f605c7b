// A byte-order mark, a comment, then #version: glslang also says #version does not come first, EXPECT: error@:1 compile "a UTF-8 byte-order mark (the bytes EF BB BF) precedes '#version': glslang"
// which is the mark's doing too: one error names the mark.
#version 330 core
out vec4 FragColor;
void main()
{
    FragColor = vec4(1.0);
}
