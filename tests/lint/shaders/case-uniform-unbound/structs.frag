#version 330 core
// fires_structs.yaml leaves out the members with an EXPECT below; silent_structs.yaml binds them all.
// Structs, nested structs and arrays of structs for the case-uniform-unbound cases.
in vec2 TexCoords;
out vec4 FragColor;
struct Attenuation { float constant; float linear; };
struct Light { vec3 position; vec3 color; Attenuation atten; };
struct Spot { vec3 position; vec3 direction; float cutOff; };
struct Material { sampler2D diffuse; vec3 specular; float shininess; vec3 emission; };
struct Kernel { float w[3]; vec2 step; };
uniform Light light;  // EXPECT: warning@:15 case-uniform-unbound "uniform 'light.atten.linear' is used but never bound (it renders as zero) by case "
uniform Light lights[2];  // EXPECT: warning@:15 case-uniform-unbound "uniform 'lights[1].color' is used but never bound (it renders as zero) by case "
uniform Light pointLights[2];  // EXPECT: warning@:15 case-uniform-unbound "uniform 'pointLights[0].position' is used but never bound (it renders as zero) by case ", warning@:15 case-uniform-unbound "uniform 'pointLights[1].position' is used but never bound (it renders as zero) by case ", warning@:15 case-uniform-unbound "uniform 'pointLights[0].color' is used but never bound (it renders as zero) by case ", warning@:15 case-uniform-unbound "uniform 'pointLights[1].color' is used but never bound (it renders as zero) by case "
uniform Spot spot;  // EXPECT: warning@:14 case-uniform-unbound "uniform 'spot.cutOff' is used but never bound (it renders as zero) by case "
uniform Material material;          // emission is a member nothing reads; diffuse is a sampler fires_structs.yaml gives no texture -- EXPECT: warning@:18 case-uniform-unbound "uniform 'material.specular' is used but never bound (it renders as zero) by case ", warning@:18 case-uniform-unbound "sampler 'material.diffuse' (sampler2D) is used but never given a texture (run stops with an error: it would read whatever unit 0 holds; add `material.diffuse: {texture: PATH}` or `{generate: ...}`) by case "
uniform Kernel kernel;  // EXPECT: warning@:16 case-uniform-unbound "uniform 'kernel.w' is used but never bound (it renders as zero) by case "
void main()
{
    vec3 c = light.position + light.color * (light.atten.constant + light.atten.linear);
    for (int i = 0; i < 2; ++i) c += lights[i].position * lights[i].color * lights[i].atten.constant;
    for (int i = 0; i < 2; ++i) c += pointLights[i].position + pointLights[i].color;
    c += spot.position + spot.direction * spot.cutOff;
    c *= texture(material.diffuse, TexCoords).rgb + material.specular * material.shininess;
    c *= kernel.w[0] + kernel.w[1] + kernel.w[2] + kernel.step.x;
    FragColor = vec4(c, 1.0);
}
