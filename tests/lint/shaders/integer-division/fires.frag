#version 330 core
out vec4 FragColor;
uniform int count;
uniform int total;
void main()
{
    float half_ = 1/2; // EXPECT: integer-division
    float ratio = float(count / total); // EXPECT: integer-division
    FragColor = vec4(half_, ratio, 0.0, 1.0);
}
