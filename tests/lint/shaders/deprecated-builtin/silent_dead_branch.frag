#version 330 core
// Code in a group the preprocessor drops is not compiled: the 1.10 branch may use the old names.
out vec4 FragColor;
uniform sampler2D tex;
in vec2 uv;
void main()
{
#if __VERSION__ < 140
    gl_FragColor = texture2D(tex, uv);
#else
    FragColor = texture(tex, uv);
#endif
#ifdef LEGACY_OUTPUT
    gl_FragData[0] = vec4(1.0);
#endif
}
