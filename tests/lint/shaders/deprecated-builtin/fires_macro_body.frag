#version 330 core
// A removed function that a macro's body calls: reported where the macro is used, naming it.
#define SAMPLE(t, c) texture2D(t, c)
#define OUTPUT gl_FragColor
in vec2 uv;
uniform sampler2D tex;
void main()
{
    vec4 c = SAMPLE(tex, uv); // EXPECT: warning@:14 deprecated-builtin "'texture2D' (from the macro 'SAMPLE') is not part of the core profile: use texture()"
    OUTPUT = c; // EXPECT: warning@:5 deprecated-builtin "'gl_FragColor' (from the macro 'OUTPUT') is not part of the core profile: declare 'out vec4 FragColor;' and write that"
}
