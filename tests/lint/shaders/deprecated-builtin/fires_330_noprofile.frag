#version 330
// 3.30 with no profile word is the core profile too.
in vec2 uv;
uniform sampler2D tex;
void main()
{
    gl_FragColor = texture2DLod(tex, uv, 2.0); // EXPECT: warning@:5 deprecated-builtin "'gl_FragColor' is not part of the core profile: declare 'out vec4 FragColor;' and write that", warning@:20 deprecated-builtin "'texture2DLod' is not part of the core profile: use textureLod()"
}
