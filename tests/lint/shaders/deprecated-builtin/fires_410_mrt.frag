#version 410 core
// GLSL 4.10 core (the last version glslang still accepts these in): a deferred G-buffer pass
// through gl_FragData, and the old texture calls in every position an expression can take.
in vec2 uv;
in vec3 normal;
in vec3 position;
uniform sampler2D albedoMap;
uniform sampler2D warpMap;
uniform samplerCube envMap;
uniform sampler3D lut;
uniform sampler2DShadow shadowMap;
uniform bool useEnv;

vec4 albedo(vec2 at) {
    return texture2D(albedoMap, at); // EXPECT: warning@:12 deprecated-builtin "'texture2D' is not part of the core profile: use texture()"
}

void main()
{
    vec2 warped = texture2D(albedoMap, texture2D(warpMap, uv).xy).xy; // EXPECT: warning@:19 deprecated-builtin "'texture2D' is not part of the core profile: use texture()", warning@:40 deprecated-builtin "'texture2D' is not part of the core profile: use texture()"
    vec4 spaced = texture2D (albedoMap, uv); // EXPECT: warning@:19 deprecated-builtin "'texture2D' is not part of the core profile: use texture()"
    vec4 env = useEnv ? textureCube(envMap, normal) : vec4(0.0); // EXPECT: warning@:25 deprecated-builtin "'textureCube' is not part of the core profile: use texture()"
    float lit = shadow2D(shadowMap, position).r; // EXPECT: warning@:17 deprecated-builtin "'shadow2D' is not part of the core profile: use texture()"
    vec3 graded = vec3(0.0);
    for (int i = 0; i < 2; ++i)
        graded += texture3D(lut, position * float(i)).rgb; // EXPECT: warning@:19 deprecated-builtin "'texture3D' is not part of the core profile: use texture()"
    vec4 projected = texture2DProj(albedoMap, vec4(position, 1.0)); // EXPECT: warning@:22 deprecated-builtin "'texture2DProj' is not part of the core profile: use textureProj()"
    gl_FragData[0] = albedo(uv + warped) * lit + env + spaced; // EXPECT: warning@:5 deprecated-builtin "'gl_FragData' is not part of the core profile: declare 'layout(location = N) out vec4 ...;' outputs"
    gl_FragData[1] = vec4(normal * 0.5 + 0.5, 1.0); // EXPECT: warning@:5 deprecated-builtin "'gl_FragData' is not part of the core profile: declare 'layout(location = N) out vec4 ...;' outputs"
    gl_FragData[2] = vec4(graded, 1.0) + projected; // EXPECT: warning@:5 deprecated-builtin "'gl_FragData' is not part of the core profile: declare 'layout(location = N) out vec4 ...;' outputs"
}
