#version 330 core
// The file tests __VERSION__ too: the directive is what counts.
out vec4 FragColor;
void main()
{
#if __VERSION__ >= 330
    FragColor = vec4(1.0);
#else
    FragColor = vec4(0.0);
#endif
}
