#include "version_header.glsl"
// The stage's text starts with the included #version (shadercheck expands #include itself).
out vec4 FragColor;
void main()
{
    FragColor = vec4(1.0);
}
