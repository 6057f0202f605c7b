// EXPECT: error@:1 missing-version "no #version directive: drivers compile"
out vec4 FragColor;
void main()
{
    FragColor = vec4(1.0);
}
