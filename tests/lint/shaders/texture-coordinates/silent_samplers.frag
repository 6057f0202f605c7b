#version 330 core
out vec4 FragColor;
in vec4 ShadowCoord;
in vec4 ProjCoord;
in vec3 VolumeCoord;
in vec3 Direction;
in vec2 TexCoords;
uniform sampler2DShadow shadowMap;
uniform sampler2D projected;
uniform sampler3D volume;
uniform samplerCube environment;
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
