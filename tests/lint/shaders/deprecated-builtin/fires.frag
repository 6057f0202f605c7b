#version 330 core
varying vec3 vColor; // EXPECT: deprecated-builtin
uniform sampler2D tex;
void main()
{
    gl_FragColor = texture2D(tex, vColor.xy) * vec4(vColor, 1.0); // EXPECT: deprecated-builtin, deprecated-builtin
}
