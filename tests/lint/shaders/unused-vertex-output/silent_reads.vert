#version 400 core
// silent_reads.*: every output is read by the fragment shader, in the ways a fragment shader reads one.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec2 aTexCoords;
uniform mat4 mvp;
out vec3 vColor;
out vec2 vUv;
out float vAlpha;
out vec3 vAmbient;
struct Surface { vec3 albedo; float roughness; };
out Surface vSurface;
out vec3 vEmission;
out vec3 vLayers[2];
flat out int vMode;
out vec3 vNormal;
out vec3 vRim;
void set_uv(out vec2 uv) { uv = aTexCoords; }  // written through an out parameter
void main()
{
    vColor = aNormal;
    set_uv(vUv);
    vAlpha = 1.0;
    vAmbient = vec3(0.1);
    vSurface.albedo = vec3(0.8);
    vSurface.roughness = 0.5;
    vEmission = vec3(0.0);
    vLayers[0] = aPos;
    vLayers[1] = aNormal;
    vMode = 1;
    vNormal = aNormal;
    vRim = aNormal;
    gl_Position = mvp * vec4(aPos, 1.0);
}
