#version 400 core
in vec3 vColor;       // through interpolateAtCentroid()
in vec2 vUv;          // as an argument
in float vAlpha;      // only in the discard condition
in vec3 vAmbient;     // by a function defined after main(), declared by a prototype
struct Surface { vec3 albedo; float roughness; };
in Surface vSurface;  // one member read
in vec3 vEmission;    // through a macro
in vec3 vLayers[2];   // one element read
flat in int vMode;    // only in a switch
in vec3 vNormal;      // only in a ternary's branch
in vec3 vRim;         // by a helper of a helper
#define EMISSION vEmission
out vec4 FragColor;
vec3 ambient();
float checker(vec2 uv) { return mod(floor(uv.x) + floor(uv.y), 2.0); }
vec3 rim_inner() { return vRim * 0.1; }
vec3 rim() { return rim_inner(); }
void main()
{
    if (vAlpha < 0.5) discard;
    vec3 c = interpolateAtCentroid(vColor) * checker(vUv) + ambient() + vSurface.albedo + EMISSION + vLayers[1];
    switch (vMode) {
        case 1: c *= 0.5; break;
        default: break;
    }
    c += gl_FrontFacing ? vNormal : vec3(0.0);
    FragColor = vec4(c + rim(), 1.0);
}
vec3 ambient() { return vAmbient; }
