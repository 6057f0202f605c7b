#version 330 core
// Every other texture lookup GLSL 1.40 removed from the core profile.
in vec4 coord;
out vec4 FragColor;
uniform sampler1D line;
uniform sampler2D tex;
uniform sampler3D volume;
uniform samplerCube sky;
uniform sampler1DShadow lineShadow;
uniform sampler2DShadow shadowMap;
void main()
{
    vec4 c = texture1D(line, coord.x); // EXPECT: warning@:14 deprecated-builtin "'texture1D' is not part of the core profile: use texture()"
    c += texture1DProj(line, coord.xy); // EXPECT: warning@:10 deprecated-builtin "'texture1DProj' is not part of the core profile: use textureProj()"
    c += texture1DLod(line, coord.x, 0.0); // EXPECT: warning@:10 deprecated-builtin "'texture1DLod' is not part of the core profile: use textureLod()"
    c += texture1DProjLod(line, coord.xy, 0.0); // EXPECT: warning@:10 deprecated-builtin "'texture1DProjLod' is not part of the core profile: use textureProjLod()"
    c += texture2DProjLod(tex, coord.xyz, 1.0); // EXPECT: warning@:10 deprecated-builtin "'texture2DProjLod' is not part of the core profile: use textureProjLod()"
    c += texture3DProj(volume, coord); // EXPECT: warning@:10 deprecated-builtin "'texture3DProj' is not part of the core profile: use textureProj()"
    c += texture3DLod(volume, coord.xyz, 0.0); // EXPECT: warning@:10 deprecated-builtin "'texture3DLod' is not part of the core profile: use textureLod()"
    c += texture3DProjLod(volume, coord, 0.0); // EXPECT: warning@:10 deprecated-builtin "'texture3DProjLod' is not part of the core profile: use textureProjLod()"
    c += textureCubeLod(sky, coord.xyz, 2.0); // EXPECT: warning@:10 deprecated-builtin "'textureCubeLod' is not part of the core profile: use textureLod()"
    c += shadow1D(lineShadow, coord.xyz); // EXPECT: warning@:10 deprecated-builtin "'shadow1D' is not part of the core profile: use texture()"
    c += shadow1DProj(lineShadow, coord); // EXPECT: warning@:10 deprecated-builtin "'shadow1DProj' is not part of the core profile: use textureProj()"
    c += shadow1DLod(lineShadow, coord.xyz, 0.0); // EXPECT: warning@:10 deprecated-builtin "'shadow1DLod' is not part of the core profile: use textureLod()"
    c += shadow1DProjLod(lineShadow, coord, 0.0); // EXPECT: warning@:10 deprecated-builtin "'shadow1DProjLod' is not part of the core profile: use textureProjLod()"
    c += shadow2DProj(shadowMap, coord); // EXPECT: warning@:10 deprecated-builtin "'shadow2DProj' is not part of the core profile: use textureProj()"
    c += shadow2DLod(shadowMap, coord.xyz, 0.0); // EXPECT: warning@:10 deprecated-builtin "'shadow2DLod' is not part of the core profile: use textureLod()"
    c += shadow2DProjLod(shadowMap, coord, 0.0); // EXPECT: warning@:10 deprecated-builtin "'shadow2DProjLod' is not part of the core profile: use textureProjLod()"
    FragColor = c;
}
