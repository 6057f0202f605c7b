/* shared header */ #version 330 core
// A comment before #version on its line is whitespace to the preprocessor.
out vec4 FragColor;
void main()
{
    FragColor = vec4(1.0);
}
