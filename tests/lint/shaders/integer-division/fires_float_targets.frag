#version 330 core
// Integer quotients that become floats where the statement's words do not say so: a built-in
// with no integer form of the parameter, a macro, an uppercase hex literal, literal arithmetic
// around the quotient, a ?: branch.
#define RATIO 1/3
out vec4 FragColor;
uniform int count;
uniform int total;
uniform bool wide;

void main()
{
    float s = sqrt(count / 2); // EXPECT: warning@:26 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float m = mix(0.0, 1.0, count / total); // EXPECT: warning@:35 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float p = pow(2.0, count / 4); // EXPECT: warning@:30 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float r = RATIO; // EXPECT: warning@:15 integer-division "integer division 1/3 is 0, not 0.3333; write 1.0/3.0"
    float h = 0XFF/2; // EXPECT: warning@:19 integer-division "integer division 0XFF/2 is 127, not 127.5; write 255.0/2.0"
    float sum = 1/2 + 1; // EXPECT: warning@:18 integer-division "integer division 1/2 is 0, not 0.5; write 1.0/2.0"
    float pick = wide ? 7/2 : 1; // EXPECT: warning@:26 integer-division "integer division 7/2 is 3, not 3.5; write 7.0/2.0"
    FragColor = vec4(s + m + p + r + h + sum + pick);
}
