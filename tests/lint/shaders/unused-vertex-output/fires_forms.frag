#version 330 core
in vec3 rimNormal; // EXPECT: note@:9 unused-vertex-output "the fragment shader's unused input 'rimNormal' is declared here"
in vec3 Normal; // EXPECT: note@:9 unused-vertex-output "the fragment shader's unused input 'Normal' is declared here"
in vec2 uvBase; // EXPECT: note@:9 unused-vertex-output "the fragment shader's unused input 'uvBase' is declared here"
noperspective in vec2 screenUv; // EXPECT: note@:23 unused-vertex-output "the fragment shader's unused input 'screenUv' is declared here"
flat in int materialIndex; // EXPECT: note@:13 unused-vertex-output "the fragment shader's unused input 'materialIndex' is declared here"
in float weights[4]; // EXPECT: note@:10 unused-vertex-output "the fragment shader's unused input 'weights' is declared here"
struct Surface { vec3 albedo; float roughness; };
in Surface surface; // EXPECT: note@:12 unused-vertex-output "the fragment shader's unused input 'surface' is declared here"
in vec3 fogColor; // EXPECT: note@:9 unused-vertex-output "the fragment shader's unused input 'fogColor' is declared here"
in vec3 tint; // EXPECT: note@:9 unused-vertex-output "the fragment shader's unused input 'tint' is declared here"
in vec3 color;
out vec4 FragColor;
// Nothing calls it: the rim term was never wired in.
vec3 rim() { return rimNormal; }
// Only the vec3 overload reads tint, and only the float one is called.
vec3 tinted(float k) { return vec3(k); }
vec3 tinted(vec3 c) { return c * tint; }
void main()
{
    vec3 Normal = vec3(0.0, 0.0, 1.0);  // a local hides the input
    vec3 c = color * max(Normal.z, 0.0) * tinted(0.5);
#ifdef USE_FOG
    c = mix(c, fogColor, 0.5);  // USE_FOG is never defined: compiled out
#endif
    FragColor = vec4(c, 1.0);
}
