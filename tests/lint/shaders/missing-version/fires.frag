// EXPECT: missing-version
out vec4 FragColor;
void main()
{
    FragColor = vec4(1.0);
}
