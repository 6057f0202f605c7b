#version 330 core
// fires_types.yaml binds none of the uniforms with an EXPECT below; silent_types.yaml binds them all.
in vec2 TexCoords;
in vec3 Shade;
out vec4 FragColor;
uniform vec3 tint;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'tint' is used but never bound (it renders as zero) by case "
uniform ivec2 cells;
uniform uint seed;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'seed' is used but never bound (it renders as zero) by case "
uniform uvec3 ids;  // EXPECT: warning@:15 case-uniform-unbound "uniform 'ids' is used but never bound (it renders as zero) by case "
uniform bool useMap;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'useMap' is used but never bound (it renders as zero) by case "
uniform bvec2 mask;  // EXPECT: warning@:15 case-uniform-unbound "uniform 'mask' is used but never bound (it renders as zero) by case "
uniform vec2 scale;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'scale' is used but never bound (it renders as zero) by case "
uniform vec4 color4;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'color4' is used but never bound (it renders as zero) by case "
uniform mat2 rot;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'rot' is used but never bound (it renders as zero) by case "
uniform int modes[2];  // EXPECT: warning@:13 case-uniform-unbound "uniform 'modes' is used but never bound (it renders as zero) by case "
uniform vec3 offsets[2];  // EXPECT: warning@:14 case-uniform-unbound "uniform 'offsets' is used but never bound (it renders as zero) by case "
uniform float ambient;              // read only through a function main calls -- EXPECT: warning@:15 case-uniform-unbound "uniform 'ambient' is used but never bound (it renders as zero) by case "
uniform vec3 lightColor;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'lightColor' is used but never bound (it renders as zero) by case "
uniform vec3 viewPos;               // shadercheck sets it to the camera position
uniform sampler2D diffuseMap;       // a sampler: it takes a texture, which fires_types.yaml does not give -- EXPECT: warning@:19 case-uniform-unbound "sampler 'diffuseMap' (sampler2D) is used but never given a texture (run stops with an error: it would read whatever unit 0 holds; add `diffuseMap: {texture: PATH}` or `{generate: ...}`) by case "
uniform float unusedBias;           // NOLINT(unused-uniform): read nowhere, so GL drops it
uniform float helperOnly;           // NOLINT(unused-uniform): read only by a function nothing calls
uniform float exposure;             // NOLINT(case-uniform-unbound): suppressed at its declaration
float ambientTerm() { return ambient; }
float unusedHelper() { return helperOnly; }
void main()
{
    vec3 c = Shade + tint + vec3(cells, 0.0) + float(seed) + vec3(ids) + vec3(rot * scale, 0.0) + color4.rgb;
    c += float(modes[0] + modes[1]) + offsets[0] + offsets[1] + ambientTerm() + lightColor + viewPos;
    if (useMap) c *= texture(diffuseMap, TexCoords).rgb;
    if (mask.x || mask.y) c *= exposure;
    FragColor = vec4(c, 1.0);
}
