#version 410 core
// The core replacements themselves: explicit outputs (two render targets) and texture(),
// textureProj(), textureLod(), texelFetch() on 2D, cube, 3D and shadow samplers.
in vec2 uv;
in vec3 dir;
layout(location = 0) out vec4 albedoOut;
layout(location = 1) out vec4 extraOut;
uniform sampler2D tex;
uniform samplerCube sky;
uniform sampler3D volume;
uniform sampler2DShadow shadowMap;
void main()
{
    float lit = texture(shadowMap, dir);
    albedoOut = texture(tex, uv) * lit + textureProj(tex, vec3(uv, 1.0)) + textureLod(tex, uv, 1.0);
    extraOut = texture(sky, dir) + texture(volume, dir) + texelFetch(tex, ivec2(0), 0);
}
