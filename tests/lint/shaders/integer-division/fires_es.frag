#version 300 es
// OpenGL ES 3.00: the same truncation in an ES fragment shader.
precision mediump float;
uniform int frame;
out vec4 fragColor;
void main()
{
    float blink = float(frame / 30); // EXPECT: warning@:31 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    fragColor = vec4(vec3(2/3), blink); // EXPECT: warning@:28 integer-division "integer division 2/3 is 0, not 0.6667; write 2.0/3.0"
}
