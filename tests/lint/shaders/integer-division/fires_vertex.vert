#version 150
// A vertex shader: an integer vertex attribute and a uniform count divided into floats.
in vec3 aPos;
in int aIndex;
uniform int total;
uniform mat4 mvp;
out float vFade;
void main()
{
    vFade = float(aIndex / total); // EXPECT: warning@:26 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    gl_PointSize = 5/2; // EXPECT: warning@:21 integer-division "integer division 5/2 is 2, not 2.5; write 5.0/2.0"
    gl_Position = mvp * vec4(aPos, 1.0);
}
