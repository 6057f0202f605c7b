#version 120
// A GLSL 1.20 shader may use the old names: there is no core profile to leave.
varying vec2 TexCoord;
uniform sampler2D tex;
void main()
{
    gl_FragColor = texture2D(tex, TexCoord);
}
