#version 330 core
// More vectors that are unit length when they meet dot() or reflect(), or that the rule rightly leaves alone.
in vec3 Normal;
in vec3 FragPos;
in vec2 TexCoords;
in mat3 TBN;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform sampler2D normalMap;
out vec4 FragColor;

// Parameters: whether the caller normalized them is the caller's business.
float lambert(vec3 n, vec3 l) { return max(dot(n, l), 0.0); }
// A normalize of one's own: the rule does not look into it, and it is unit length.
vec3 unit(vec3 v) { return v / length(v); }

// Two-sided lighting: the normal is normalized, then flipped; -n is as long as n.
float two_sided() {
    vec3 n = normalize(Normal);
    if (!gl_FrontFacing) n = -n;
    return dot(n, normalize(lightPos - FragPos));
}
// Divided by its own length, kept for the falloff.
float divided_by_length() {
    vec3 L = lightPos - FragPos;
    float dist = length(L);
    L /= dist;
    return dot(normalize(Normal), L) / (dist * dist);
}
// Normalized by a helper, or by hand with inversesqrt.
float by_hand() {
    vec3 n = normalize(Normal);
    vec3 d = lightPos - FragPos;
    return dot(n, unit(lightPos - FragPos)) + dot(n, d * inversesqrt(dot(d, d)));
}
// Normalized arguments handed to a helper.
float through_helper() {
    return lambert(normalize(Normal), normalize(lightPos - FragPos));
}
// The squared length of the interpolated normal, to see how much it shrank.
float shrinkage() {
    return dot(Normal, Normal);
}
// Both choices of a ternary normalized.
float both_choices() {
    vec3 n = gl_FrontFacing ? normalize(Normal) : -normalize(Normal);
    return dot(n, normalize(viewPos - FragPos));
}
// A halfway vector built with += and normalized before it is used.
float halfway_renormalized() {
    vec3 H = normalize(lightPos - FragPos);
    H += normalize(viewPos - FragPos);
    H = normalize(H);
    return pow(max(dot(normalize(Normal), H), 0.0), 32.0);
}
// A normal from a normal map, through the TBN basis and normalize().
float normal_mapped() {
    vec3 n = texture(normalMap, TexCoords).rgb * 2.0 - 1.0;
    n = normalize(TBN * n);
    return dot(n, normalize(lightPos - FragPos));
}
// Fresnel with both vectors normalized, in either order.
float fresnel() {
    vec3 v = normalize(viewPos - FragPos);
    return pow(1.0 - max(dot(v, normalize(Normal)), 0.0), 5.0);
}
// A branch that normalizes on both sides.
float both_branches(bool near) {
    vec3 L;
    if (near) L = normalize(lightPos - FragPos);
    else L = normalize(lightPos);
    return dot(normalize(Normal), L);
}

void main()
{
    float s = two_sided() + divided_by_length() + by_hand() + through_helper() + shrinkage() + both_choices() +
              halfway_renormalized() + normal_mapped() + fresnel() + both_branches(FragPos.z < 1.0);
    FragColor = vec4(vec3(s), 1.0);
}
