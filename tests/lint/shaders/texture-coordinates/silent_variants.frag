#version 330 core
out vec4 FragColor;
in vec3 FragPos;
in vec3 Normal;
in vec2 Flipped;
in vec2 Transformed;
in vec2 FromFunction;
in vec2 FromLocal;
in vec2 Toggled;
in vec2 FromHelper;
in vec2 Scrolled;
in vec2 ScreenUV;
struct Material { sampler2D diffuse; sampler2D specular; sampler2D emission; };
uniform Material material;
uniform sampler2D palette;
uniform vec3 lightPos;
uniform float time;
void main()
{
    // diffuse, specular and emission maps at the same passed-on coordinates
    vec3 c = texture(material.diffuse, Flipped).rgb;
    c *= texture(material.specular, Flipped).rgb;
    c += texture(material.emission, Flipped).rgb;
    c *= texture(material.diffuse, Transformed).rgb * texture(material.diffuse, FromFunction).rgb;
    c *= texture(material.diffuse, FromLocal).rgb * texture(material.diffuse, Toggled).rgb;
    c *= texture(material.diffuse, FromHelper).rgb * texture(material.diffuse, Scrolled).rgb;
    c *= texture(material.diffuse, ScreenUV).rgb;
    vec2 wobble = Flipped + 0.01 * vec2(sin(time), cos(time));  // computed in the fragment shader
    c *= texture(material.diffuse, wobble).rgb;
    c *= texture(palette, vec2(0.5)).rgb;                        // one fixed texel, on purpose
    c *= texelFetch(palette, ivec2(gl_FragCoord.xy) % 8, 0).rgb; // texel indices, not coordinates
    float diff = max(dot(normalize(Normal), normalize(lightPos - FragPos)), 0.0);
    FragColor = vec4(c * diff, 1.0);
}
