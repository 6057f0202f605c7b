#version 400 core
// Every uniform here is read by code main() reaches, in one of the many ways a shader reads one.
in vec2 TexCoords;
out vec4 FragColor;
uniform vec3 baseColor;
uniform vec3 highlight;      // read only by the overload main() calls
uniform vec3 tintColor;      // read through a macro
uniform vec3 ambient;        // read by a function defined after main(), declared by a prototype
uniform sampler2D sizeOnly;  // textureSize() reads the sampler too
uniform sampler2D layers[3]; // an array of samplers, one element read
uniform int layer;           // an index
uniform int sampleCount;     // a loop bound
uniform float alphaCutoff;   // only in the discard condition
uniform bool inverted;       // only in a ternary's condition
uniform int mode;            // only in a switch
uniform float phase;         // passed as modf()'s input (its out argument is a local)
uniform vec3 fogColor;       // read in an #ifdef branch that is enabled
#define TINT tintColor
#define USE_FOG

vec3 glow(float k) { return vec3(k); }
vec3 glow(vec3 c) { return c + highlight; }
vec3 ambient_term();

void main()
{
    vec4 t = texture(layers[layer], TexCoords);
    if (t.a < alphaCutoff) discard;
    vec3 c = glow(baseColor) * TINT + ambient_term();
    for (int i = 0; i < sampleCount; ++i) c += t.rgb / float(sampleCount);
    c += vec3(textureSize(sizeOnly, 0), 0.0) * 0.0;
    switch (mode) {
        case 1: c *= 0.5; break;
        default: break;
    }
    float whole;
    c *= modf(phase, whole);
#ifdef USE_FOG
    c = mix(c, fogColor, 0.1);
#endif
    FragColor = vec4(inverted ? vec3(1.0) - c : c, 1.0);
}

vec3 ambient_term() { return ambient; }
