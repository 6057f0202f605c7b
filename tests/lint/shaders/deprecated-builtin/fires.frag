#version 330 core
varying vec3 vColor; // EXPECT: warning@:1 deprecated-builtin "'varying' is not part of"
uniform sampler2D tex;
void main()
{
    gl_FragColor = texture2D(tex, vColor.xy) * vec4(vColor, 1.0); // EXPECT: warning@:5 deprecated-builtin "'gl_FragColor' is not part of", warning@:20 deprecated-builtin "'texture2D' is not part of"
}
