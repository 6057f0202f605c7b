#version 130
// GLSL 1.30 deprecated these names but kept them; only 1.40 (core) removed them.
in vec2 TexCoord;
uniform sampler2D tex;
void main()
{
    gl_FragColor = texture2D(tex, TexCoord);
}
