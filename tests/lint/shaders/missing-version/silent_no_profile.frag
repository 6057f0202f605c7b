#version 330
// No profile word: 3.30 core by default, still a version.
out vec4 FragColor;
void main()
{
    FragColor = vec4(1.0);
}
