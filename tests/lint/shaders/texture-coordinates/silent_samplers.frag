#version 330 core
out vec4 FragColor;
in vec4 ShadowCoord;
in vec4 ProjCoord;
in vec3 VolumeCoord;
in vec3 Direction;
in vec2 TexCoords;
uniform sampler2DShadow shadowMap; // EXPECT: warning@:25 case-uniform-unbound "'shadowMap' (sampler2DShadow) is used but never given a texture (a case gives textures only to single sampler2D uniforms, so run stops with an error)"
uniform sampler2D projected;
uniform sampler3D volume; // EXPECT: warning@:19 case-uniform-unbound "'volume' (sampler3D) is used but never given a texture (a case gives textures only to single sampler2D uniforms, so run stops with an error)"
uniform samplerCube environment; // EXPECT: warning@:21 case-uniform-unbound "'environment' (samplerCube) is used but never given a texture (a case gives textures only to single sampler2D uniforms, so run stops with an error)"
uniform sampler2D diffuseMap;
void main()
{
    float lit = texture(shadowMap, ShadowCoord.xyz);
    vec3 p = textureProj(projected, ProjCoord).rgb;
    vec3 v = texture(volume, VolumeCoord).rgb;
    vec3 e = texture(environment, Direction).rgb;
    vec3 d = texture(diffuseMap, TexCoords * 2.0).rgb; // the cube's coordinates, scaled
    FragColor = vec4((d + p + v + e) * lit, 1.0);
}
