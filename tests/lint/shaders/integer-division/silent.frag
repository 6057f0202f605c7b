#version 330 core
out vec4 FragColor;
uniform int count;
uniform int total;
void main()
{
    float half_ = 1.0/2.0;
    int quarter = 9/4;
    float whole = 4/2;
    float ratio = float(count) / float(total);
    int index = count / 2;
    FragColor = vec4(half_, ratio, float(quarter + index) + whole, 1.0);
}
