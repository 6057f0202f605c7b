#version 140
// The fragment side of fires_140.vert: gl_FragColor written one part at a time.
varying vec3 vNormal; // EXPECT: warning@:1 deprecated-builtin "'varying' is not part of the core profile: use 'in'"
centroid varying vec2 vTexCoord; // EXPECT: warning@:10 deprecated-builtin "'varying' is not part of the core profile: use 'in'"
uniform sampler2D diffuseMap;
void main()
{
    gl_FragColor.rgb = texture2D(diffuseMap, vTexCoord).rgb * normalize(vNormal).z; // EXPECT: warning@:5 deprecated-builtin "'gl_FragColor' is not part of the core profile: declare 'out vec4 FragColor;' and write that", warning@:24 deprecated-builtin "'texture2D' is not part of the core profile: use texture()"
    gl_FragColor.a = 1.0; // EXPECT: warning@:5 deprecated-builtin "'gl_FragColor' is not part of the core profile: declare 'out vec4 FragColor;' and write that"
}
