#version 330 core
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;
struct Material { vec3 diffuse; float shininess; };
uniform Material material; // EXPECT: warning@:18 case-uniform-unbound "uniform 'material.shininess' is used but never bound (it renders as zero) by case "
uniform vec3 lightPos;
uniform vec3 lightColor; // EXPECT: warning@:14 case-uniform-unbound "uniform 'lightColor' is used but never bound (it renders as zero) by case "
uniform float strengths[3]; // EXPECT: warning@:15 case-uniform-unbound "uniform 'strengths' is used but never bound (it renders as zero) by case "
uniform int mode; // EXPECT: warning@:13 case-uniform-unbound "uniform 'mode' is used but never bound (it renders as zero) by case "
uniform sampler2D tex; // EXPECT: warning@:19 case-uniform-unbound "sampler 'tex' (sampler2D) is used but never given a texture (run stops with an error: it would read whatever unit 0 holds; add `tex: {texture: PATH}` or `{generate: ...}`) by case "
uniform vec3 viewPos;
void main()
{
    float diff = max(dot(normalize(Normal), normalize(lightPos - FragPos)), 0.0);
    vec3 v = normalize(viewPos - FragPos);
    FragColor = vec4(diff * material.diffuse * lightColor * strengths[2] + material.shininess * 0.0 + v * float(mode), 1.0) *
                texture(tex, vec2(0.5));
}
