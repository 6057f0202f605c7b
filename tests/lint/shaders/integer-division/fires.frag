#version 330 core
out vec4 FragColor;
uniform int count;
uniform int total;
void main()
{
    float half_ = 1/2; // EXPECT: warning@:20 integer-division "integer division 1/2 is 0,"
    float ratio = float(count / total); // EXPECT: warning@:31 integer-division "integer division converted to float:"
    FragColor = vec4(half_, ratio, 0.0, 1.0);
}
