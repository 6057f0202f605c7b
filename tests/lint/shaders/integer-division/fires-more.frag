#version 420 core
// More integer divisions whose fraction is lost: literals in every place a float expression
// goes, and integer quotients of members, elements, swizzles and macros that become floats.
#define HALF(x) ((x) / 2)
in vec2 TexCoords;
out vec4 FragColor;
struct Grid { int cells; int rows; };
uniform Grid grid;
uniform int counts[4];
uniform ivec2 size;
uniform int count;
uniform int total;
layout(std140, binding = 0) uniform Params { int levels; int steps; } params;
const int kCount = 10;
const float kStep = float(kCount / 3); // EXPECT: warning@:34 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
const float kThird = 1/3; // EXPECT: warning@:23 integer-division "integer division 1/3 is 0, not 0.3333; write 1.0/3.0"
uniform float gain = 3/2; // EXPECT: warning@:23 integer-division "integer division 3/2 is 1, not 1.5; write 3.0/2.0"

float third() { return 1/3; } // EXPECT: warning@:25 integer-division "integer division 1/3 is 0, not 0.3333; write 1.0/3.0"

void main()
{
    vec2 pair = vec2(1/2, 1/3); // EXPECT: warning@:23 integer-division "integer division 1/2 is 0, not 0.5; write 1.0/2.0", warning@:28 integer-division "integer division 1/3 is 0, not 0.3333; write 1.0/3.0"
    float octal = 010/3; // EXPECT: warning@:22 integer-division "integer division 010/3 is 2, not 2.667; write 8.0/3.0"
    float unsigned_ = float(5u/2u); // EXPECT: warning@:31 integer-division "integer division 5u/2u is 2, not 2.5; write 5.0/2.0"
    float negated = -1/2; // EXPECT: warning@:23 integer-division "integer division -1/2 is 0, not -0.5; write -1.0/2.0"
    float pi = 22/7; // EXPECT: warning@:18 integer-division "integer division 22/7 is 3, not 3.143; write 22.0/7.0"
    float scaled_after = 7 / 2 * 1.0; // EXPECT: warning@:28 integer-division "integer division 7/2 is 3, not 3.5; write 7.0/2.0"
    float blend = mix(TexCoords.x, TexCoords.y, 1/2); // EXPECT: warning@:50 integer-division "integer division 1/2 is 0, not 0.5; write 1.0/2.0"
    float gate = TexCoords.x > 1/2 ? 1.0 : 0.0; // EXPECT: warning@:33 integer-division "integer division 1/2 is 0, not 0.5; write 1.0/2.0"
    float member = float(grid.cells / grid.rows); // EXPECT: warning@:37 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float element = counts[1] / 4; // EXPECT: warning@:31 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float aspect = float(size.x / size.y); // EXPECT: warning@:33 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float level = float(params.levels / params.steps); // EXPECT: warning@:39 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float accumulated = 0.0;
    accumulated += count / 2; // EXPECT: warning@:26 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float product = (count / 2) * 0.5; // EXPECT: warning@:28 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    double wide = count / 3; // EXPECT: warning@:25 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    mat2 m = mat2(total / 2); // EXPECT: warning@:25 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float halved = HALF(count); // EXPECT: warning@:20 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    bool over = count / 2 > 0.5; // EXPECT: warning@:23 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    float ramp = 0.0;
    for (int i = 0; i < 4; ++i)
        ramp += float(i / 3); // EXPECT: warning@:25 integer-division "integer division converted to float: the fraction is lost before the conversion; divide as float, e.g. float(a) / float(b)"
    FragColor = vec4(kStep + kThird + gain + third() + pair.x + pair.y + octal + unsigned_ + negated + pi + scaled_after +
                     blend + gate + member + element + aspect + level + accumulated + product + float(wide) + m[0][0] +
                     halved + float(over) + ramp);
}
