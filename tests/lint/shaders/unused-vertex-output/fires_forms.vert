#version 330 core
// Linted with fires_forms.frag: outputs the fragment shader never reads, in the forms they take.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec2 aTexCoords;
uniform mat4 mvp;
uniform bool wireframe;
out vec3 barycentric; // EXPECT: warning@:10 unused-vertex-output "vertex output 'barycentric' is never read by the fragment shader"
out vec3 rimNormal; // EXPECT: warning@:10 unused-vertex-output "vertex output 'rimNormal' is never read by the fragment shader (it declares the input but does not use it)"
out vec3 Normal; // EXPECT: warning@:10 unused-vertex-output "vertex output 'Normal' is never read by the fragment shader (it declares the input but does not use it)"
out vec2 uvBase, uvDetail; // EXPECT: warning@:10 unused-vertex-output "vertex output 'uvBase' is never read by the fragment shader (it declares the input but does not use it)", warning@:18 unused-vertex-output "vertex output 'uvDetail' is never read by the fragment shader"
out vec3 worldPos; // EXPECT: warning@:10 unused-vertex-output "vertex output 'worldPos' is never read by the fragment shader"
noperspective out vec2 screenUv; // EXPECT: warning@:24 unused-vertex-output "vertex output 'screenUv' is never read by the fragment shader (it declares the input but does not use it)"
// Declared and never written or read: a leftover of a removed fog term.
out float fogDepth; // EXPECT: warning@:11 unused-vertex-output "vertex output 'fogDepth' is never read by the fragment shader"
flat out int materialIndex; // EXPECT: warning@:14 unused-vertex-output "vertex output 'materialIndex' is never read by the fragment shader (it declares the input but does not use it)"
out float weights[4]; // EXPECT: warning@:11 unused-vertex-output "vertex output 'weights' is never read by the fragment shader (it declares the input but does not use it)"
struct Surface { vec3 albedo; float roughness; };
out Surface surface; // EXPECT: warning@:13 unused-vertex-output "vertex output 'surface' is never read by the fragment shader (it declares the input but does not use it)"
out vec3 fogColor; // EXPECT: warning@:10 unused-vertex-output "vertex output 'fogColor' is never read by the fragment shader (it declares the input but does not use it)"
out vec3 tint; // EXPECT: warning@:10 unused-vertex-output "vertex output 'tint' is never read by the fragment shader (it declares the input but does not use it)"
out vec3 color;
void main()
{
    // Written in one branch only: still an output the fragment shader would have to read.
    if (wireframe) barycentric = vec3(1.0, 0.0, 0.0);
    rimNormal = aNormal;
    Normal = aNormal;
    uvBase = aTexCoords;
    uvDetail = aTexCoords * 8.0;
    // Read back by the vertex shader itself, never by the fragment shader.
    worldPos = aPos;
    screenUv = worldPos.xy;
    materialIndex = 2;
    for (int i = 0; i < 4; ++i) weights[i] = 0.25;
    surface.albedo = vec3(0.8);
    surface.roughness = 0.5;
    fogColor = vec3(0.5);
    tint = vec3(1.0);
    color = aNormal * 0.5 + 0.5;
    gl_Position = mvp * vec4(aPos, 1.0);
}
