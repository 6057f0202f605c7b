#version 330 core
// Names that look like the removed ones but are not them.
in vec2 uv;
out vec4 FragColor;
// Struct members may be called texture2D or shadow2D: only a call to the built-in counts.
struct Weights { float texture2D; float shadow2D; float textureCube; };
uniform Weights weights;
// A newer sampler type whose name starts with a removed function's.
uniform sampler2DArray layers;
// Names that merely contain a removed word.
float attributeScale = 0.5;
float varyingBias = 0.25;
vec4 sample_texture2D(vec2 at) { return texture(layers, vec3(at, 0.0)); }
void main()
{
    // gl_FragColor = texture2D(tex, uv); /* varying */ -- old names in comments are not code
    float w = weights.texture2D + weights.shadow2D + weights.textureCube;
    FragColor = sample_texture2D(uv) * (w + attributeScale + varyingBias);
}
